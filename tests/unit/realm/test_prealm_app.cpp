#include <boost/test/unit_test.hpp>
#include <chrono>
#include <thread>

#include "AppUnitTest.h"
#include "InProcessComms.h"
#include "PRealm.h"
#include "RealmCast.h"
#include "WatchCast.h"
#include "realm_test_mail.h"

using moos::test::contains;

namespace {

struct Started {
  PRealm app;
  InProcessComms comms{"pRealm", "ben"};
  explicit Started(const std::string& block = "") {
    const std::string mission = "Community = ben\nTERM_REPORTING = false\n" + block;
    BOOST_REQUIRE(app.StartUp("pRealm", MissionFile::fromString(mission, "b.moos"), comms));
    comms.Connect();
    comms.Deliver(realmMail("DB_RWSUMMARY", kProxSummary, "MOOSDB_ben", 1));
    app.Step();
  }
};
}  // namespace

BOOST_AUTO_TEST_CASE(no_block_is_fine_and_the_summary_is_shadowed_and_announced) {
  Started s;
  BOOST_TEST(s.app.GetAppCast().getConfigWarningCount() == 0u, moos::test::appcastText(s.app));
  for (const char* v : {"REALMCAST_REQ", "DB_RWSUMMARY", "NAV_X", "PROX_CLEAR", "PROXONOI_PID"})
    BOOST_TEST(s.comms.Subscriptions().has(v), v);
  BOOST_TEST(moos::test::postedValues(s.comms, "REALMCAST_CHANNELS") ==
             std::vector<std::string>{"node=ben#channels=MOOSDB_ben,pProxonoi,uSimMarineX,"});
  const std::string r = moos::test::appcastText(s.app);
  BOOST_TEST(contains(r, "  RelCast Interval: 0.80\n  Summary Interval: 5.00\n"), r);
  BOOST_TEST(contains(r,
                      "  MOOSDB Name: MOOSDB_ben\n   Known Apps: 3\n"
                      "   Known Apps: MOOSDB_ben,pProxonoi,uSimMarineX\n"),
             r);
  BOOST_TEST(contains(r, "  Unique Vars: 9\n"), r);
}

BOOST_AUTO_TEST_CASE(parameters_out_of_range_are_clipped) {
  Started s(
      "ProcessConfig = pRealm\n{\n  relcast_interval = 0.1\n  summary_interval = 60\n"
      "  wrap_length = 40\n  msg_max_history = 3\n}\n");
  const std::string r = moos::test::appcastText(s.app);
  BOOST_TEST(s.app.GetAppCast().getConfigWarningCount() == 0u, r);
  BOOST_TEST(contains(r, "RelCast Interval: 0.40"), r);
  BOOST_TEST(contains(r, "Summary Interval: 10.00"), r);
  BOOST_TEST(contains(r, "Wrap Length:  40"), r);
  BOOST_TEST(contains(r, "Max Msg Hist: 3"), r);
}

BOOST_AUTO_TEST_CASE(a_realmcast_request_is_answered_with_the_channels_report) {
  Started s;
  s.comms.Deliver(realmMail("NAV_X", 5408.0, "uSimMarineX", MOOSTime()));
  s.comms.Deliver("REALMCAST_REQ", "client=pmv,duration=5,nocom,proc=pProxonoi", "pMarineViewer");
  s.app.Step();
  const auto casts = moos::test::postedValues(s.comms, "REALMCAST");
  BOOST_REQUIRE(casts.size() == 1u);
  auto cast = RealmCast::parse(casts[0]);
  BOOST_REQUIRE(cast);
  BOOST_TEST(cast->node == "ben");
  BOOST_TEST(cast->proc == "pProxonoi");
  BOOST_TEST(cast->count == 1u);
  std::string text;
  for (const std::string& l : cast->lines) text += l + "\n";
  BOOST_TEST(contains(text, "Variable     Source       Time"), text);
  BOOST_TEST(!contains(text, "Comm"), text);
  BOOST_TEST(contains(text, "NAV_X        uSimMarineX"), text);
  const std::string r = moos::test::appcastText(s.app);
  BOOST_TEST(contains(r, "Client pmv, new pipe: pProxonoi"), r);
  BOOST_TEST(contains(r, "Total RealmCasts: 1"), r);
  BOOST_TEST(contains(r, "(1)    "), r);
  // An active client, with about 5 s to go.
  BOOST_TEST(contains(r, "Client  Active  Content\n------  ------  -------\npmv     "), r);
}

BOOST_AUTO_TEST_CASE(a_watch_request_is_answered_with_watchcasts) {
  Started s;
  s.comms.Deliver(realmMail("NAV_X", 5408.0, "uSimMarineX", 123.0));
  s.comms.Deliver("REALMCAST_REQ", "client=pmv,duration=5,vars=NAV_X:PROX_CLEAR", "pMarineViewer");
  s.app.Step();
  const auto casts = moos::test::postedValues(s.comms, "WATCHCAST");
  BOOST_REQUIRE(casts.size() == 1u);  // PROX_CLEAR was never written
  auto w = WatchCast::parse(casts[0]);
  BOOST_REQUIRE(w);
  BOOST_TEST(w->var == "NAV_X");
  BOOST_TEST(w->value == "5408");
  BOOST_TEST(w->source == "uSimMarineX");
  BOOST_TEST(w->time == 123.0);
  BOOST_TEST(contains(moos::test::appcastText(s.app), "Total WatchCasts: 1"));
}

BOOST_AUTO_TEST_CASE(a_bad_request_is_a_run_warning) {
  Started s;
  s.comms.Deliver("REALMCAST_REQ", "client=pmv,proc=pHelmIvP", "pMarineViewer");
  s.app.Step();
  BOOST_TEST(s.app.GetAppCast().getRunWarningCount() == 1u);
  BOOST_TEST(moos::test::postedValues(s.comms, "REALMCAST").empty());
}
