// Our Bravo-, Charlie- and Delta-like missions (missions/s2_bravo, s3_charlie, s4_delta),
// each run by its own launch.sh headless in lock-step (docs/lockstep.md) in a scratch folder
// on a free port, as a user runs it; pMissionEval's grade must be pass, and the log must show
// what the mission is for: the modes' survey and return (Bravo), a full loiter turn then station
// keeping (Charlie), the dive under the ceiling and the periodic surfacing (Delta). Also: a
// launch.sh stopped by SIGTERM takes its whole mission down with it.
#include <dirent.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "MOOSTime.h"
#include "MissionHarness.h"

using moos::test::TestProcess;
using namespace mission_test;

namespace {

std::vector<LogEntry> runGraded(const std::string& mission, TempDir& dir,
                                const std::vector<std::string>& vars) {
  runLaunch(mission, dir.path, "20", 240, {"--lockstep"});
  BOOST_TEST(slurp(dir.path + "/results.txt").find("grade=pass") != std::string::npos);
  const std::string alog = findAlog(dir.path);
  BOOST_REQUIRE_MESSAGE(!alog.empty(), "no .alog in " << dir.path);
  return readLog(alog, vars);
}

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Each process's parent, from /proc.
std::vector<std::pair<pid_t, pid_t>> processParents() {
  std::vector<std::pair<pid_t, pid_t>> out;
  DIR* proc = ::opendir("/proc");
  BOOST_REQUIRE(proc);
  while (dirent* e = ::readdir(proc)) {
    const pid_t pid = static_cast<pid_t>(std::atoi(e->d_name));
    if (pid <= 0) continue;
    std::ifstream stat("/proc/" + std::string(e->d_name) + "/stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    // pid (comm) state ppid ...: comm may hold spaces, so read after the last ')'.
    const auto close = line.rfind(')');
    if (close == std::string::npos) continue;
    char state = 0;
    int ppid = 0;
    if (std::sscanf(line.c_str() + close + 1, " %c %d", &state, &ppid) == 2 && state != 'Z')
      out.emplace_back(pid, static_cast<pid_t>(ppid));
  }
  ::closedir(proc);
  return out;
}

// `root` and every live process descending from it.
std::set<pid_t> descendants(pid_t root) {
  std::set<pid_t> tree{root};
  const auto parents = processParents();
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& [pid, ppid] : parents)
      if (tree.count(ppid) && tree.insert(pid).second) grew = true;
  }
  return tree;
}

bool alive(pid_t pid) {
  for (const auto& [p, ppid] : processParents())
    if (p == pid) return true;
  return false;
}

}  // namespace

// Hierarchical modes: the box's four corners once, in order, then home; MODE goes
// ACTIVE:SURVEYING, ACTIVE:RETURNING, and INACTIVE once the return's DEPLOY = false parks it.
BOOST_AUTO_TEST_CASE(bravo) {
  TempDir dir;
  const auto log = runGraded("s2_bravo", dir, with(kGradedRunVars, {"MODE"}));
  checkGradedRun(log, {"40,-30", "40,-130", "130,-130", "130,-30"}, 1);
  std::vector<std::string> modes;
  for (const LogEntry& e : log)
    if (e.var == "MODE" && (modes.empty() || modes.back() != e.val)) modes.push_back(e.val);
  if (!modes.empty() && modes.front() == "INACTIVE") modes.erase(modes.begin());  // parked
  const std::vector<std::string> expected{"ACTIVE:SURVEYING", "ACTIVE:RETURNING", "INACTIVE"};
  BOOST_TEST(modes == expected, boost::test_tools::per_element());
}

// A full counter-clockwise turn around the octagon before the timer's RETURN, then station
// keeping near (20,-5).
BOOST_AUTO_TEST_CASE(charlie) {
  TempDir dir;
  const auto log = runGraded(
      "s3_charlie", dir,
      {"NAV_X", "NAV_Y", "RETURN", "STATION_KEEP", "STATION_CHECK", "BHV_ERROR", "MISSION_RESULT"});
  noBehaviorErrors(log);
  double return_at = 0, station_at = 0;
  for (const LogEntry& e : log) {
    if (e.var == "RETURN" && e.val == "true" && return_at == 0) return_at = e.time;
    if (e.var == "STATION_KEEP" && e.val == "true" && station_at == 0) station_at = e.time;
  }
  BOOST_REQUIRE_MESSAGE(return_at > 0, "the loiter clock never posted RETURN = true");
  BOOST_REQUIRE_MESSAGE(station_at > return_at, "the return never ended in station keeping");
  // Swept angle around the centre while on the polygon (radius 35, tolerance band 20-50).
  const Point centre{25, -80};
  double swept = 0, last = 0;
  bool on = false;
  double worst_station = 0;
  Point pos;
  for (const LogEntry& e : log) {
    if (e.var == "NAV_X") pos.x = std::stod(e.val);
    if (e.var != "NAV_Y") continue;
    pos.y = std::stod(e.val);
    if (e.time < return_at) {
      const double r = dist(pos, centre);
      const double a = std::atan2(pos.y - centre.y, pos.x - centre.x);
      if (r < 20 || r > 50) {
        on = false;
        continue;
      }
      if (on) swept += std::remainder(a - last, 2 * M_PI);
      on = true;
      last = a;
    } else if (e.time > station_at + 20) {
      worst_station = std::max(worst_station, dist(pos, Point{20, -5}));
    }
  }
  BOOST_CHECK_MESSAGE(swept > 2 * M_PI, "less than a full counter-clockwise turn: " << swept);
  BOOST_CHECK_MESSAGE(worst_station <= 13.0, "station keeping strayed " << worst_station << " m");
}

// The UUV dives to its depth under the 10 m ceiling, surfaces during the loiter, surveys the
// bow tie and comes home.
BOOST_AUTO_TEST_CASE(delta) {
  TempDir dir;
  const auto log = runGraded("s4_delta", dir, with(kGradedRunVars, {"NAV_DEPTH", "SURVEY"}));
  double deepest = 0, survey_at = 0;
  bool dived = false, surfaced_after_dive = false, home = false;
  for (const LogEntry& e : log) {
    if (e.var == "SURVEY" && e.val == "true" && survey_at == 0) survey_at = e.time;
    // Home, the helm stops deciding and the vehicle coasts down a little (as the
    // original's Delta vehicle does): the ceiling is the mission's, checked until then.
    if (e.var == "DEPLOY" && e.val == "false" && survey_at > 0) home = true;
    if (e.var != "NAV_DEPTH" || home) continue;
    const double d = std::stod(e.val);
    deepest = std::max(deepest, d);
    if (d >= 3.0) dived = true;
    if (dived && d < 0.5 && survey_at == 0) surfaced_after_dive = true;
  }
  BOOST_CHECK_MESSAGE(dived, "never deeper than 3 m (deepest " << deepest << ")");
  BOOST_CHECK_MESSAGE(deepest <= 11.0, "the 10 m ceiling (tolerance 1) was passed: " << deepest);
  BOOST_CHECK_MESSAGE(surfaced_after_dive, "no periodic surfacing during the loiter");
  BOOST_REQUIRE(!log.empty());
  std::vector<std::string> hits;
  for (const LogEntry& e : log)
    if (e.var == "WPT_HIT") hits.push_back(e.val);
  BOOST_REQUIRE_MESSAGE(hits.size() >= 2u, "the bow tie survey hit " << hits.size() << " points");
  BOOST_TEST(hits.front() == "70,-90");  // the bow tie's first corner (docs/geometry.md)
  checkGradedRun(log, hits, 1);
}

// SIGTERM to a running launch.sh (as `kill PID` sends it, to the script alone) stops its
// pAntler and every process the mission started within 2 s, and the script exits.
BOOST_AUTO_TEST_CASE(launch_script_stops_its_mission_on_sigterm) {
  TempDir dir;
  TestProcess launch("/bin/bash", {launchScript("s1_alpha"), "10", "--nogui", "--dir=" + dir.path,
                                   "--max_time=3000"});
  StopGuard guard{launch};
  BOOST_REQUIRE(launch.waitForOutput("port=", 10));
  const int port = std::stoi(launch.output().substr(launch.output().find("port=") + 5));
  // The mission is up once the helm drives (pAutoPoke deployed it).
  auto c = connectTo(port, "sigterm_test_watcher");
  c->registerVar("IVPHELM_STATE");
  BOOST_REQUIRE_MESSAGE(waitFor(
                            *c,
                            [](const CMOOSMsg& m) {
                              return m.GetKey() == "IVPHELM_STATE" && m.GetString() == "DRIVE";
                            },
                            30),
                        "the mission never started driving");
  c.reset();
  const std::set<pid_t> tree = descendants(launch.pid());
  BOOST_TEST_MESSAGE(tree.size() << " processes in the mission");
  BOOST_REQUIRE_GE(tree.size(), 10u);  // the script, pAntler, uMayFinish, nine apps

  const double start = MOOSLocalTime();
  BOOST_REQUIRE_EQUAL(::kill(launch.pid(), SIGTERM), 0);
  const auto status = launch.waitExit(2.0);
  BOOST_REQUIRE_MESSAGE(status.has_value(), "launch.sh still running 2 s after SIGTERM");
  std::vector<pid_t> left;
  do {
    left.clear();
    for (pid_t p : tree)
      if (alive(p)) left.push_back(p);
    if (!left.empty()) ::usleep(20000);  // polling /proc: nothing to wait on for others' exits
  } while (!left.empty() && MOOSLocalTime() - start < 2.0);
  BOOST_TEST_MESSAGE("stopped in " << MOOSLocalTime() - start << " s");
  BOOST_CHECK_MESSAGE(left.empty(), left.size() << " processes of the mission still alive 2 s "
                                                   "after SIGTERM, e.g. pid "
                                                << (left.empty() ? 0 : left.front()));
  BOOST_CHECK(WIFEXITED(*status) && WEXITSTATUS(*status) == 2);
}
