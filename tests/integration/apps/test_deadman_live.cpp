// pDeadManPost against a real MOOSDB at warp 10 (guide ch. 59): no deadflag while the
// heartbeat comes every 2 s, RETURN=true about max_noheart (10 s) after it stops, once;
// with the "reset" policy once more per further 10 s of silence.
#include <boost/test/unit_test.hpp>

#include "LiveMission.h"
#include "MOOSTime.h"
#include "TestProcess.h"

using namespace moos::test;

namespace {
constexpr double kWarp = 10;

std::string block(const std::string& policy) {
  return "ProcessConfig = pDeadManPost\n{\n  AppTick = 4\n  CommsTick = 4\n"
         "  heartbeat_var = CONTINUE_MISSION\n  max_noheart = 10\n"
         "  active_at_start = false\n  post_policy = " +
         policy + "\n  deadflag = RETURN = true\n  deadflag = DEAD_CODE = 7\n}\n";
}

// Heartbeats every 2 s of MOOS time (0.2 s real) for `beats` beats; returns the MOOS time
// of the last one.
double beat(Observer& obs, int beats) {
  double last = 0;
  for (int i = 0; i < beats; ++i) {
    if (i > 0) obs.waitFor([] { return false; }, 2.0 / kWarp);
    last = MOOSTime();
    obs.client().notify("CONTINUE_MISSION", "ok");
  }
  return last;
}
}  // namespace

BOOST_AUTO_TEST_CASE(deadflags_follow_the_silence_of_the_heartbeat) {
  MOOSDBProcess db({"--moos_time_warp=10"}, "Community = alpha\n");
  SetMOOSTimeWarp(kWarp);
  LiveMission mission(db, kWarp, block("once"));
  Observer obs(db.port(), "deadman_watch", {"RETURN", "DEAD_CODE", "APPCAST"});
  TestProcess app("pDeadManPost", {mission.path});
  BOOST_REQUIRE_MESSAGE(obs.waitFor([&] { return !obs.on("APPCAST").empty(); }, 20),
                        app.errorOutput());
  // Not active before the first heartbeat: 15 s of silence post nothing.
  obs.waitFor([] { return false; }, 15 / kWarp);
  BOOST_TEST(obs.on("RETURN").empty());

  const double stopped = beat(obs, 10);  // 20 s of heartbeats
  BOOST_TEST(obs.on("RETURN").empty());
  BOOST_REQUIRE(obs.waitForValue("RETURN", "true", 10));
  const double after = obs.on("RETURN")[0].GetTime() - stopped;
  BOOST_TEST(after >= 9.5);   // max_noheart after the last heartbeat
  BOOST_TEST(after <= 11.5);  // plus an iteration (0.25 s) and the wire
  BOOST_REQUIRE(obs.waitFor([&] { return !obs.on("DEAD_CODE").empty(); }, 5));
  BOOST_TEST(obs.on("DEAD_CODE")[0].GetDouble() == 7.0);

  // "once": a second silence posts nothing more.
  beat(obs, 2);
  obs.waitFor([] { return false; }, 15 / kWarp);
  BOOST_TEST(obs.on("RETURN").size() == 1u);
}

BOOST_AUTO_TEST_CASE(reset_policy_posts_once_per_timeout) {
  MOOSDBProcess db({"--moos_time_warp=10"}, "Community = alpha\n");
  SetMOOSTimeWarp(kWarp);
  LiveMission mission(db, kWarp, block("reset"));
  Observer obs(db.port(), "deadman_watch", {"RETURN", "APPCAST"});
  TestProcess app("pDeadManPost", {mission.path});
  BOOST_REQUIRE(obs.waitFor([&] { return !obs.on("APPCAST").empty(); }, 20));
  beat(obs, 1);
  BOOST_REQUIRE(obs.waitFor([&] { return obs.on("RETURN").size() >= 3; }, 10));
  const auto posts = obs.on("RETURN");
  BOOST_TEST(posts[1].GetTime() - posts[0].GetTime() >= 9.5);
  BOOST_TEST(posts[1].GetTime() - posts[0].GetTime() <= 11.0);
  BOOST_TEST(posts[2].GetTime() - posts[1].GetTime() >= 9.5);
}
