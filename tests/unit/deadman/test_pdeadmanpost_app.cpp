// pDeadManPost through InProcessComms at a high warp: the deadflags posted with their types
// when the heartbeat stops, the Listing 59.2 appcast, and configuration warnings.
#include <boost/test/unit_test.hpp>
#include <chrono>

#include "AppUnitTest.h"
#include "InProcessComms.h"
#include "MissionFile.h"
#include "PDeadManPost.h"

using moos::test::contains;

namespace {

std::string mission(const std::string& block) {
  return moos::test::blockMission("pDeadManPost", "  AppTick = 50\n" + block,
                                  "MOOSTimeWarp = 100\n");
}

// Steps the app until `done` or 5 s of real time pass.
template <class Done>
bool stepUntil(PDeadManPost& app, Done done) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    app.Step();
  }
  return true;
}

}  // namespace

// Listing 59.2's configuration: inactive until the first heartbeat, then RETURN=true on each
// iteration once 60 s pass without one (60 s at warp 100 is 0.6 s of real time).
BOOST_AUTO_TEST_CASE(heartbeat_stops_and_the_deadflags_repeat_until_it_returns) {
  PDeadManPost app;
  InProcessComms comms("pDeadManPost", "alpha");
  BOOST_REQUIRE(app.StartUp("pDeadManPost",
                            MissionFile::fromString(mission("  heartbeat_var = CONTINUE\n"
                                                            "  max_noheart = 60\n"
                                                            "  active_at_start = false\n"
                                                            "  post_policy = repeat\n"
                                                            "  deadflag = RETURN=true\n"
                                                            "  deadflag = DEAD_COUNT=3\n"),
                                                    "d.moos"),
                            comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, moos::test::appcastText(app));
  comms.Connect();
  BOOST_TEST(comms.Subscriptions().has("CONTINUE"));
  app.Step();
  std::string text = moos::test::appcastText(app);
  BOOST_TEST(contains(text,
                      "       heart_var: CONTINUE\n     max_noheart: 60\n"
                      " active_at_start: false\n     post_policy: repeat\n"
                      "       deadflags: (2)"),
             text);
  BOOST_TEST(contains(text, "  Time Remaining: N/A"), text);
  BOOST_TEST(contains(text, "               [1] RETURN=true\n               [2] DEAD_COUNT=3"),
             text);

  comms.Deliver("CONTINUE", "anything");
  app.Step();
  BOOST_TEST(contains(moos::test::appcastText(app), "      Heartbeats: 1"),
             moos::test::appcastText(app));
  BOOST_REQUIRE(stepUntil(app, [&] { return comms.PostedTo("RETURN").size() >= 2; }));
  BOOST_TEST(comms.PostedTo("RETURN")[0].GetString() == "true");
  BOOST_TEST(comms.PostedTo("DEAD_COUNT")[0].IsDouble());
  BOOST_TEST(contains(moos::test::appcastText(app), "  Time Remaining: 0\n"),
             moos::test::appcastText(app));

  comms.Deliver("CONTINUE", 1.0);
  app.Step();
  const size_t posted = comms.PostedTo("RETURN").size();
  app.Step();
  BOOST_TEST(comms.PostedTo("RETURN").size() == posted);  // a heartbeat stops the repeats
}

// The defaults: active at start, 10 s, once.
BOOST_AUTO_TEST_CASE(defaults_post_once_after_ten_quiet_seconds) {
  PDeadManPost app;
  InProcessComms comms("pDeadManPost", "alpha");
  BOOST_REQUIRE(app.StartUp(
      "pDeadManPost",
      MissionFile::fromString(mission("  heartbeat_var = HB\n  deadflag = STATION_KEEP = true\n"),
                              "o.moos"),
      comms));
  comms.Connect();
  BOOST_REQUIRE(stepUntil(app, [&] { return !comms.PostedTo("STATION_KEEP").empty(); }));
  comms.Deliver("HB", 1.0);
  const auto later = std::chrono::steady_clock::now() + std::chrono::milliseconds(250);
  while (std::chrono::steady_clock::now() < later) app.Step();  // 25 s of MOOS time
  BOOST_TEST(comms.PostedTo("STATION_KEEP").size() == 1u);
  BOOST_TEST(contains(moos::test::appcastText(app), "Total Postings: 1"),
             moos::test::appcastText(app));
}

BOOST_AUTO_TEST_CASE(bad_configuration_is_named) {
  PDeadManPost app;
  InProcessComms comms("pDeadManPost", "alpha");
  BOOST_REQUIRE(app.StartUp("pDeadManPost",
                            MissionFile::fromString(mission("  post_policy = twice\n"
                                                            "  max_noheart = -3\n"
                                                            "  deadflag = RETURN\n"
                                                            "  active_on_start = false\n"),
                                                    "b.moos"),
                            comms));
  const std::string text = moos::test::appcastText(app);
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 5u, text);
  BOOST_TEST(contains(text, "expected once, repeat or reset"), text);
  BOOST_TEST(contains(text, "no heartbeat_var"), text);
  BOOST_TEST(contains(text, " active_at_start: false"), text);
}
