// Missions with obstacles, headless:
//   - alpha_obstacles: our missions/s1_alpha_obstacles in lock-step, one vehicle surveying across a
//   field
//     gen_obstacles made; pMissionEval's pass, and from the log: every obstacle met, none hit;
//   - bo_alpha: the original's Bo-Alpha fleet (../shared/fixtures/missions/m34_bo_alpha)
//     launched by its own `launch.sh --nogui --xlaunched 10` with our programs on PATH, in a
//     network namespace of the test's own (the mission's ports are fixed), operated as the
//     original's reference run was (../shared/fixtures/logs/m34_bo_alpha/HOW.md): deployed
//     once both helms are parked and the shoreside hears both vehicles, recalled 600 s later.
//     Both vehicles cross the obstacle field on their loiter legs and come home to station
//     keeping with no collision per uFldCollObDetect (the original's run: 9 encounters, 3 near
//     misses, 0 collisions).
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <set>

#include "FleetLaunch.h"
#include "MissionHarness.h"

using namespace mission_test;

namespace {

double lastValue(const std::vector<LogEntry>& log, const std::string& var, double otherwise) {
  double v = otherwise;
  for (const LogEntry& e : log)
    if (e.var == var) v = std::stod(e.val);
  return v;
}

size_t spawnsOf(const std::vector<LogEntry>& log, const std::string& prefix) {
  size_t n = 0;
  for (const LogEntry& e : log)
    if (e.var == "IVPHELM_LIFE_EVENT" && e.val.find("bname=" + prefix) != std::string::npos &&
        e.val.find("event=spawn") != std::string::npos)
      ++n;
  return n;
}

std::set<std::string> reportedNames(const std::vector<LogEntry>& log) {
  std::set<std::string> names;
  for (const LogEntry& e : log)
    if (e.val.rfind("NAME=", 0) == 0) names.insert(e.val.substr(5, e.val.find(',') - 5));
  return names;
}

// How often the track crosses x = `at` (the middle of the obstacle region).
int crossings(const std::vector<Point>& t, double at) {
  int n = 0;
  for (size_t i = 1; i < t.size(); ++i)
    if ((t[i - 1].x - at) * (t[i].x - at) < 0) ++n;
  return n;
}

}  // namespace

BOOST_AUTO_TEST_CASE(alpha_obstacles) {
  TempDir dir;
  runLaunch("s1_alpha_obstacles", dir.path, "20", 240, {"--lockstep"});
  const std::vector<LogEntry> log =
      readLog(findAlog(dir.path),
              {"OB_TOTAL_ENCOUNTERS", "OB_TOTAL_COLLISIONS", "OB_GLOBAL_MIN", "IVPHELM_LIFE_EVENT",
               "BHV_ERROR", "NAV_X", "NAV_Y", "OBSTACLE_ALERT", "MISSION_RESULT"});
  noBehaviorErrors(log);
  BOOST_TEST(lastValue(log, "OB_TOTAL_COLLISIONS", -1) == 0);
  BOOST_TEST(lastValue(log, "OB_TOTAL_ENCOUNTERS", 0) >= 10);
  const double closest = lastValue(log, "OB_GLOBAL_MIN", -1);
  BOOST_TEST(closest >= 1.0);
  BOOST_TEST_MESSAGE("alpha_obstacles: closest approach " << closest << " m");
  // Each of the field's ten obstacles was alerted and avoided by a behavior of its own.
  std::set<std::string> alerted;
  for (const LogEntry& e : log)
    if (e.var == "OBSTACLE_ALERT") alerted.insert(e.val.substr(e.val.rfind("#id=") + 4));
  BOOST_TEST(alerted.size() == 10u);
  BOOST_TEST(spawnsOf(log, "avd_ob_ob_") >= 10u);
  // The survey's five rows cross the region (x 20..120) five times, the way home once more.
  BOOST_TEST(crossings(track(log), 70) >= 5);
}

BOOST_AUTO_TEST_CASE(bo_alpha, *boost::unit_test::precondition(namespacesAvailable)) {
  FleetLaunch run("m34_bo_alpha", "10", {}, [](const std::string&) {});
  BOOST_REQUIRE_MESSAGE(
      run.helmState("LOG_ABE", "PARK", 60) && run.helmState("LOG_BEN", "PARK", 60),
      "the helms never parked");
  BOOST_REQUIRE_MESSAGE(run.waitForLog(
                            "XLOG_SHORESIDE", {"NODE_REPORT"},
                            [](const auto& log) {
                              return reportedNames(log) == std::set<std::string>{"abe", "ben"};
                            },
                            60),
                        "the shoreside never heard both vehicles");
  // The shoreside's DEPLOY button, then RETURN 600 s of mission time later.
  run.poke("shoreside",
           "DEPLOY_ALL=true MOOS_MANUAL_OVERRIDE_ALL=false AVOID_ALL=true RETURN_ALL=false "
           "STATION_KEEP_ALL=false");
  double deployed = -1;
  BOOST_REQUIRE(run.waitForLog(
      "XLOG_SHORESIDE", {"DEPLOY_ALL", "DB_UPTIME"},
      [&](const std::vector<LogEntry>& log) {
        for (const LogEntry& e : log)
          if (e.var == "DEPLOY_ALL" && deployed < 0) deployed = e.time;
        return deployed >= 0 && log.back().time >= deployed + 600;
      },
      600.0 / 10 + 60));
  run.poke("shoreside", "RETURN_ALL=true STATION_KEEP_ALL=false");
  for (const char* v : {"LOG_ABE", "LOG_BEN"})
    BOOST_CHECK_MESSAGE(run.waitForLog(
                            v, {"MODE"},
                            [](const std::vector<LogEntry>& log) {
                              return !log.empty() &&
                                     log.back().val.find("STATION-KEEPING") != std::string::npos;
                            },
                            60),
                        v << " never came home to station keeping");
  run.stop();

  const std::vector<LogEntry> shore =
      readLog(run.alog("XLOG_SHORESIDE"),
              {"OB_TOTAL_ENCOUNTERS", "OB_TOTAL_NEAR_MISSES", "OB_TOTAL_COLLISIONS",
               "OB_COLLISION_FULL", "OB_NEAR_MISS_FULL", "OB_GLOBAL_MIN", "KNOWN_OBSTACLE"});
  BOOST_TEST(lastValue(shore, "OB_TOTAL_COLLISIONS", -1) == 0);
  for (const LogEntry& e : shore) BOOST_TEST(e.var != "OB_COLLISION_FULL", e.val);
  const double encounters = lastValue(shore, "OB_TOTAL_ENCOUNTERS", 0);
  BOOST_TEST(encounters >= 4);
  const double closest = lastValue(shore, "OB_GLOBAL_MIN", -1);
  BOOST_TEST(closest >= 1.0);
  BOOST_TEST_MESSAGE("bo_alpha: " << encounters << " encounters, "
                                  << lastValue(shore, "OB_TOTAL_NEAR_MISSES", 0)
                                  << " near misses, closest approach " << closest << " m");
  for (const char* v : {"LOG_ABE", "LOG_BEN"}) {
    BOOST_TEST_CONTEXT(v) {
      const std::vector<LogEntry> log =
          readLog(run.alog(v), {"NAV_X", "NAV_Y", "IVPHELM_LIFE_EVENT", "BHV_ERROR"});
      noBehaviorErrors(log);
      // The loiter legs take each vehicle across the field (x 30..120) and back.
      BOOST_TEST(crossings(track(log), 75) >= 2);
      BOOST_TEST(spawnsOf(log, "avd_ob_ob_") >= 1u);
    }
  }
}
