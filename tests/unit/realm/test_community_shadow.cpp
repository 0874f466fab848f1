#include <boost/test/unit_test.hpp>

#include "CommunityShadow.h"
#include "realm_test_mail.h"

BOOST_AUTO_TEST_CASE(a_summary_names_apps_and_variables_to_shadow) {
  CommunityShadow s("ben");
  CommunityShadow::Change c = s.applyRWSummary(kProxSummary);
  BOOST_TEST(c.new_apps == std::vector<std::string>({"pProxonoi", "uSimMarineX"}),
             boost::test_tools::per_element());
  BOOST_TEST(c.new_vars.size() == 9u);  // each variable once, subscribed or published
  BOOST_TEST(s.knownApps() == std::vector<std::string>({"MOOSDB_ben", "pProxonoi", "uSimMarineX"}),
             boost::test_tools::per_element());
  BOOST_TEST(s.subscriptions("pProxonoi").count("PROX_CLEAR") == 1u);
  BOOST_TEST(s.publications("pProxonoi").count("PROXONOI_PID") == 1u);
  BOOST_TEST(s.subscribedVarCount() == 6u);  // APPCAST_REQ NAV_X NAV_Y NODE_REPORT PROX_CLEAR
                                             // DESIRED_THRUST
  BOOST_TEST(s.publishedVarCount() == 5u);
  BOOST_TEST(s.uniqueVarCount() == 9u);
  // The same summary again brings nothing new; an app gone from it is gone.
  BOOST_TEST(s.applyRWSummary(kProxSummary).new_vars.empty());
  s.applyRWSummary("uSimMarineX=NAV_X&NAV_X:NAV_Y");
  BOOST_TEST(s.knownApps().size() == 2u);
  BOOST_TEST(s.subscriptions("pProxonoi").empty());
}

BOOST_AUTO_TEST_CASE(wildcard_subscriptions_are_not_shadowed) {
  CommunityShadow s("ben");
  auto c = s.applyRWSummary("pLogger=*:NAV_*:DEPLOY&PLOGGER_STATUS");
  BOOST_TEST(c.new_vars == std::vector<std::string>({"DEPLOY", "PLOGGER_STATUS"}),
             boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(mail_keeps_the_latest_and_the_db_channel_is_what_the_db_wrote) {
  CommunityShadow s("ben");
  s.applyRWSummary(kProxSummary);
  s.onMail(realmMail("NAV_X", 5400.0, "uSimMarineX", 100));
  s.onMail(realmMail("NAV_X", 5408.0, "uSimMarineX", 111.69));
  s.onMail(realmMail("DB_UPTIME", 99.0, "MOOSDB_ben", 111));
  BOOST_REQUIRE(s.latest("NAV_X"));
  BOOST_TEST(s.latest("NAV_X")->GetDouble() == 5408.0);
  BOOST_TEST(!s.latest("PROX_CLEAR"));
  BOOST_TEST(s.publications("MOOSDB_ben") == std::set<std::string>{"DB_UPTIME"});
  BOOST_TEST(s.subscriptions("MOOSDB_ben").empty());
}
