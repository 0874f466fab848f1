// Missions of ours that put the small documented apps to work, each run by its launch.sh
// headless in lock-step (docs/lockstep.md) in a scratch folder on a free port, as a user
// runs it.
//
// s1_alpha_deadman: the Alpha vehicle kept on its survey by a heartbeat (uTimerScript ->
// pEchoVar -> CONTINUE_MISSION) that stops after a minute; pDeadManPost recalls it and it
// comes home before the survey ends.
#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <string>
#include <vector>

#include "MissionHarness.h"

using namespace mission_test;

namespace {
double firstTime(const std::vector<LogEntry>& log, const std::string& var,
                 const std::string& val = "") {
  for (const LogEntry& e : log)
    if (e.var == var && (val.empty() || e.val == val)) return e.time;
  return -1;
}

size_t count(const std::vector<LogEntry>& log, const std::string& var) {
  return std::count_if(log.begin(), log.end(), [&](const LogEntry& e) { return e.var == var; });
}
}  // namespace

BOOST_AUTO_TEST_CASE(alpha_deadman) {
  TempDir dir;
  runLaunch("s1_alpha_deadman", dir.path, "20", 240, {"--lockstep"});
  BOOST_TEST(slurp(dir.path + "/results.txt").find("grade=pass") != std::string::npos);
  const std::string alog = findAlog(dir.path);
  BOOST_REQUIRE_MESSAGE(!alog.empty(), "no .alog in " << dir.path);
  const auto log = readLog(alog, {"HEARTBEAT_RAW", "CONTINUE_MISSION", "DEADMAN_RETURN", "RETURN",
                                  "WPT_HIT", "RETURN_HOME_POS", "ARRIVED_HOME", "SURVEY_DONE",
                                  "VEHICLE_POS", "BHV_ERROR", "IVPHELM_STATE"});
  noBehaviorErrors(log);

  // Twelve beats, each echoed by pEchoVar onto CONTINUE_MISSION.
  BOOST_TEST(count(log, "HEARTBEAT_RAW") == 12u);
  BOOST_TEST(count(log, "CONTINUE_MISSION") == 12u);
  double last_beat = -1;
  for (const LogEntry& e : log)
    if (e.var == "CONTINUE_MISSION") last_beat = e.time;

  // pDeadManPost: 20 s after the last beat (plus an iteration), once; it is what sets RETURN.
  const double dead = firstTime(log, "DEADMAN_RETURN", "true");
  BOOST_REQUIRE_MESSAGE(dead > 0, "pDeadManPost never posted");
  BOOST_TEST(count(log, "DEADMAN_RETURN") == 1u);
  BOOST_TEST(dead - last_beat >= 19.5);
  BOOST_TEST(dead - last_beat <= 22.0);
  BOOST_TEST(firstTime(log, "RETURN", "true") >= dead - 0.01);

  // Home early: arrived, the survey's end never reached, fewer than its ten waypoints.
  const double home = firstTime(log, "ARRIVED_HOME", "true");
  BOOST_REQUIRE_MESSAGE(home > dead, "the vehicle did not come home after the recall");
  BOOST_TEST(firstTime(log, "SURVEY_DONE", "true") < 0);
  BOOST_TEST(count(log, "WPT_HIT") < 10u);
  auto pos = std::find_if(log.begin(), log.end(),
                          [](const LogEntry& e) { return e.var == "RETURN_HOME_POS"; });
  BOOST_REQUIRE(pos != log.end());
  BOOST_TEST(dist(parsePoint(pos->val), Point{0, 0}) <= 8.0);

  // pEchoVar's flip of the node report: "x=..,y=.." only.
  double flips = 0;
  for (const LogEntry& e : log)
    if (e.var == "VEHICLE_POS") {
      BOOST_TEST_REQUIRE(e.val.rfind("x=", 0) == 0u, e.val);
      BOOST_TEST_REQUIRE(e.val.find(",y=") != std::string::npos, e.val);
      ++flips;
    }
  BOOST_TEST(flips > 10);
}
