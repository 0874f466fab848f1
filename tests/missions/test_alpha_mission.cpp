// The Alpha mission end to end (guide ch. 3), headless, as a user runs it: every test runs
// missions/s1_alpha/launch.sh (or pAntler on the real fixture files) in its own temporary
// folder, on its own free port and community, so several run at once; nothing global is
// killed, only the processes a test started (by their process group). The verdict comes
// from the .alog, read with aloggrep: the waypoints hit in order within the capture or slip
// radius, the vehicle back home within the return behavior's radius, the helm in DRIVE and
// no BHV_ERROR.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "MOOSTime.h"
#include "MissionHarness.h"

using moos::test::TestProcess;
using moos::test::WireTestClient;
using namespace mission_test;

namespace {

const std::vector<std::string> kSurvey = {"60,-40", "60,-160", "150,-160", "180,-100", "150,-40"};

std::vector<std::string> twice(const std::vector<std::string>& pts) {
  std::vector<std::string> v = pts;
  v.insert(v.end(), pts.begin(), pts.end());
  return v;
}

void runOurAlpha(const std::string& warp, double timeout_s) {
  TempDir dir;
  const double start = MOOSLocalTime();
  runLaunch("s1_alpha", dir.path, warp, timeout_s);
  BOOST_TEST_MESSAGE("warp " << warp << ": " << MOOSLocalTime() - start << " s wall");
  const std::string alog = findAlog(dir.path);
  BOOST_REQUIRE_MESSAGE(!alog.empty(), "no .alog in " << dir.path);
  BOOST_TEST(slurp(dir.path + "/results.txt").find("grade=pass") != std::string::npos);
  checkGradedRun(readLog(alog, kGradedRunVars), twice(kSurvey), 1);
}

int portOf(const std::string& launch_output) {
  std::smatch m;
  static const std::regex re("port=([0-9]+)");
  BOOST_REQUIRE(std::regex_search(launch_output, m, re));
  return std::stoi(m[1]);
}

}  // namespace

BOOST_AUTO_TEST_CASE(alpha_warp20) { runOurAlpha("20", 240); }

BOOST_AUTO_TEST_CASE(alpha_warp100) { runOurAlpha("100", 120); }

// Real time (warp 1), shortened: tests/missions/alpha_short flies the survey's first
// waypoint once, then home, graded the same way.
BOOST_AUTO_TEST_CASE(alpha_warp1_short) {
  TempDir dir;
  const std::string short_dir = sourceDir() + "/tests/missions/alpha_short";
  runLaunch("s1_alpha", dir.path, "1", 400,
            {"--moos=" + short_dir + "/alpha.moos", "--bhv=" + short_dir + "/alpha.bhv"});
  const std::string alog = findAlog(dir.path);
  BOOST_REQUIRE_MESSAGE(!alog.empty(), "no .alog in " << dir.path);
  checkGradedRun(readLog(alog, kGradedRunVars), {kSurvey[0]}, 1);
}

// RETURN poked after the second waypoint: the vehicle goes home at once (no further
// waypoint before it is home); DEPLOY again resumes the survey where it stopped, which then
// completes and brings the vehicle home a second time.
BOOST_AUTO_TEST_CASE(alpha_return_mid_survey) {
  TempDir dir;
  TestProcess launch("/bin/bash", {launchScript("s1_alpha"), "20", "--nogui", "--dir=" + dir.path,
                                   "--max_time=1500"});
  StopGuard guard{launch};
  BOOST_REQUIRE(launch.waitForOutput("port=", 10));
  const int port = portOf(launch.output());
  auto c = connectTo(port, "alpha_test_commander");
  c->registerVar("WPT_INDEX");
  c->registerVar("ARRIVED_HOME");
  BOOST_REQUIRE_MESSAGE(waitFor(
                            *c,
                            [](const CMOOSMsg& m) {
                              return m.GetKey() == "WPT_INDEX" && m.IsDouble() &&
                                     m.GetDouble() == 2;
                            },
                            120),
                        "the survey never reached its third leg");
  poke(dir.path + "/alpha.moos", {"RETURN=true"});
  BOOST_REQUIRE_MESSAGE(
      waitFor(
          *c,
          [](const CMOOSMsg& m) { return m.GetKey() == "ARRIVED_HOME" && m.GetString() == "true"; },
          120),
      "the vehicle did not come home after RETURN");
  // The grade waits for the next arrival home; DEPLOY again resumes.
  poke(dir.path + "/alpha.moos", {"ARRIVED_HOME=false", "DEPLOY=true"});
  c.reset();
  auto status = launch.waitExit(240);
  BOOST_REQUIRE_MESSAGE(status.has_value(), "the resumed mission did not end");
  BOOST_CHECK_MESSAGE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0, launch.output());

  const std::string alog = findAlog(dir.path);
  BOOST_REQUIRE(!alog.empty());
  const auto log = readLog(alog, kGradedRunVars);
  checkGradedRun(log, twice(kSurvey), 2);
  // Between the RETURN poke and the first arrival home: no waypoint of the survey.
  bool returning = false, home = false;
  size_t hits_before = 0;
  for (const LogEntry& e : log) {
    if (!home && e.var == "WPT_HIT") {
      BOOST_CHECK_MESSAGE(!returning, "waypoint " << e.val << " hit while returning");
      ++hits_before;
    }
    if (e.var == "RETURN" && e.val == "true" && !home) returning = true;
    if (e.var == "RETURN_HOME_POS" && !home) home = true;
  }
  BOOST_TEST(returning);
  BOOST_TEST(hits_before == 2u);
}

// The real Alpha files from ../shared/fixtures, the viewer's Run line removed, nothing else
// changed: pAntler overloads the port, community and warp on its own copy. The vehicle is
// deployed as the fixture log was (uPokeDB once the helm reports PARK); the end is the return
// behavior's endflag MISSION = complete.
BOOST_AUTO_TEST_CASE(alpha_fixture_files) {
  FixtureRun run("s1_alpha", "20");
  run.deploy();
  const bool complete = run.waitForValue("MISSION", "complete", 200);
  const auto log = run.finish({"PREV", "NAV_X", "NAV_Y", "IVPHELM_STATE", "BHV_ERROR", "MISSION"});
  BOOST_REQUIRE_MESSAGE(complete, "MISSION = complete never came");

  // The fixture's survey posts PREV = $(PX),$(PY) at each waypoint (and once at the start,
  // wptflag_on_start), and the return behavior heads for (0,-20).
  std::vector<std::string> reached;
  std::vector<LogEntry> until_complete;  // the state at completion
  std::string helm_state;
  for (const LogEntry& e : log) {
    if (e.var == "MISSION") break;
    until_complete.push_back(e);
    if (e.var == "PREV")
      reached.push_back(e.val);
    else if (e.var == "IVPHELM_STATE")
      helm_state = e.val;
  }
  noBehaviorErrors(until_complete);
  const std::vector<Point> t = track(until_complete);
  BOOST_REQUIRE(!t.empty());
  const Point last_nav = t.back();
  // Drop the start-up post (the vehicle's own start, before any waypoint was reached).
  std::vector<std::string> hits;
  for (const std::string& r : reached)
    if (std::find(kSurvey.begin(), kSurvey.end(), r) != kSurvey.end()) hits.push_back(r);
  BOOST_TEST(hits == kSurvey, boost::test_tools::per_element());
  BOOST_TEST(helm_state == "DRIVE");
  BOOST_CHECK_MESSAGE(dist(last_nav, Point{0, -20}) <= 8.0,
                      "home at " << last_nav.x << "," << last_nav.y);
}
