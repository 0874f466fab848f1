#include <boost/test/unit_test.hpp>

#include "AppUnitTest.h"
#include "InProcessComms.h"
#include "PAutoPoke.h"

using moos::test::appcastText;

BOOST_AUTO_TEST_CASE(posts_once_connected_when_nothing_is_required) {
  const char* mission =
      "TERM_REPORTING = false\nProcessConfig = pAutoPoke\n{\n"
      "  flag = MOOS_MANUAL_OVERRIDE=false\n  flag = DEPLOY = true\n  flag = LOITER_IX = 3\n"
      "}\n";
  PAutoPoke app;
  InProcessComms comms("pAutoPoke", "alpha");
  BOOST_REQUIRE(app.StartUp("pAutoPoke", MissionFile::fromString(mission, "a.moos"), comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u);
  app.Step();
  BOOST_TEST(comms.PostedTo("DEPLOY").empty());  // not before connecting
  comms.Connect();
  app.Step();
  BOOST_TEST(app.flagsPosted());
  BOOST_REQUIRE(comms.PostedTo("DEPLOY").size() == 1u);
  BOOST_TEST(comms.PostedTo("DEPLOY")[0].GetString() == "true");
  BOOST_TEST(comms.PostedTo("MOOS_MANUAL_OVERRIDE")[0].GetString() == "false");
  BOOST_REQUIRE(comms.PostedTo("LOITER_IX").size() == 1u);
  BOOST_TEST(comms.PostedTo("LOITER_IX")[0].IsDouble());
  BOOST_TEST(comms.PostedTo("LOITER_IX")[0].GetDouble() == 3.0);
  app.Step();
  app.Step();
  BOOST_TEST(comms.PostedTo("DEPLOY").size() == 1u);  // once only
  BOOST_TEST(comms.Subscriptions().has("DB_RWSUMMARY"));
  BOOST_TEST(comms.Subscriptions().has("UFSB_NODE_COUNT"));
  BOOST_TEST(comms.Subscriptions().has("DEPLOY"));
  const std::string text = appcastText(app);
  BOOST_TEST(text.find("Required Nodes:0") != std::string::npos, text);
  BOOST_TEST(text.find("[1]: DEPLOY=true") != std::string::npos, text);
  BOOST_TEST(text.find("flags_posted: true") != std::string::npos, text);
}

BOOST_AUTO_TEST_CASE(waits_for_required_nodes_and_apps) {
  const char* mission =
      "TERM_REPORTING = false\nProcessConfig = pAutoPoke\n{\n  flag = DEPLOY_ALL=true\n"
      "  required_nodes = 2\n  required_apps = pHelmIvP, uSimMarineV22\n}\n";
  PAutoPoke app;
  InProcessComms comms("pAutoPoke", "shoreside");
  BOOST_REQUIRE(app.StartUp("pAutoPoke", MissionFile::fromString(mission, "s.moos"), comms));
  comms.Connect();
  app.Step();
  BOOST_TEST(!app.flagsPosted());
  comms.Deliver("UFSB_NODE_COUNT", 1.0);
  comms.Deliver("DB_RWSUMMARY", "pHelmIvP=DEPLOY_ALL&,uSimMarineV22=&NAV_X");
  app.Step();
  BOOST_TEST(!app.flagsPosted());  // one node short
  comms.Deliver("UFSB_NODE_COUNT", "2");
  comms.Deliver("DB_RWSUMMARY", "pHelmIvP=DEPLOY_ALL&");
  app.Step();
  BOOST_TEST(!app.flagsPosted());  // the simulator went away
  BOOST_TEST(appcastText(app).find("uSimMarineV22 (waiting)") != std::string::npos);
  comms.Deliver("DB_RWSUMMARY", "uSimMarineV22=&NAV_X,pHelmIvP=DEPLOY_ALL&");
  app.Step();
  BOOST_TEST(app.flagsPosted());
  BOOST_TEST(comms.PostedTo("DEPLOY_ALL").size() == 1u);
  const std::string text = appcastText(app);
  BOOST_TEST(text.find("Node Count: 2") != std::string::npos, text);
  BOOST_TEST(text.find("pHelmIvP (present)") != std::string::npos, text);
}

BOOST_AUTO_TEST_CASE(bad_config_and_mail_are_warnings_not_crashes) {
  const char* mission =
      "TERM_REPORTING = false\nProcessConfig = pAutoPoke\n{\n  flag = DEPLOY\n"
      "  flag = =3\n  required_nodes = -4\n  required_nodes_typo = 1\n}\n";
  PAutoPoke app;
  InProcessComms comms("pAutoPoke", "alpha");
  BOOST_REQUIRE(app.StartUp("pAutoPoke", MissionFile::fromString(mission, "b.moos"), comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() >= 4u);
  comms.Connect();
  comms.Deliver("UFSB_NODE_COUNT", "lots");
  comms.Deliver("DB_RWSUMMARY", 3.0);
  comms.Deliver("DB_RWSUMMARY", ",,=&&::,");
  app.Step();
  BOOST_TEST(app.flagsPosted());  // no flags: nothing to wait for, nothing posted
  BOOST_TEST(app.GetAppCast().getRunWarningCount() >= 1u);
}
