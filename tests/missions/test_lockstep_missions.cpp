// Lock-step time (docs/lockstep.md) on our Alpha, as a user runs it (missions/s1_alpha/
// launch.sh --lockstep): reruns write the same log, the mission takes a few seconds, and a
// deliberately slow app changes the wall time only. Each case runs in its own folders, ports
// and processes.
#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "MOOSTime.h"
#include "MissionHarness.h"

using namespace mission_test;
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kSurvey = {"60,-40", "60,-160", "150,-160", "180,-100", "150,-40"};

struct Run {
  double wall = 0;
  std::string alog;
};

// One graded lock-step Alpha in `dir`; the community is fixed, as it is named in the log.
Run runAlpha(const std::string& dir, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args{"--lockstep", "--community=alpha"};
  args.insert(args.end(), extra.begin(), extra.end());
  Run r;
  const double start = MOOSRealTime();
  runLaunch("s1_alpha", dir, "1", 180, args);
  r.wall = MOOSRealTime() - start;
  r.alog = findAlog(dir);
  BOOST_REQUIRE_MESSAGE(!r.alog.empty(), "no .alog in " << dir);
  BOOST_TEST(slurp(dir + "/results.txt").find("grade=pass") != std::string::npos);
  BOOST_TEST_MESSAGE("lock-step Alpha: " << r.wall << " s wall");
  return r;
}

// The log's lines with what is allowed to differ between two runs masked: the header's
// opening date, the log folder's name (stamped with the wall clock when the run began; in the
// header and in LOGGER_DIRECTORY) and the values of the <APP>_PID posts.
std::vector<std::string> maskedLog(const std::string& alog) {
  const std::string folder = fs::path(alog).parent_path().filename().string();
  std::ifstream in(alog);
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("%% FILE OPENED ON", 0) == 0) continue;
    for (size_t at; (at = line.find(folder)) != std::string::npos;)
      line.replace(at, folder.size(), "<folder>");
    std::istringstream fields(line);
    std::string time, var;
    fields >> time >> var;
    if (var.size() > 4 && var.compare(var.size() - 4, 4, "_PID") == 0) line = time + " " + var;
    out.push_back(line);
  }
  return out;
}

void checkSameLog(const std::string& a, const std::string& b) {
  const std::vector<std::string> la = maskedLog(a), lb = maskedLog(b);
  BOOST_TEST(la.size() > 100000u);
  BOOST_TEST(la.size() == lb.size());
  for (size_t i = 0; i < std::min(la.size(), lb.size()); ++i) {
    if (la[i] == lb[i]) continue;
    BOOST_ERROR("first difference at line " << i + 1 << ":\n  " << la[i] << "\n  " << lb[i]);
    return;
  }
}

// Our alpha.moos with one more app: uClientTestApp (ticking at 1 Hz) sleeping `sleep` real
// seconds in each Iterate. Written as <dir>/alpha.moos, for launch.sh --moos=.
std::string alphaWithSleeper(const std::string& dir, double sleep) {
  std::string moos = slurp(sourceDir() + "/missions/s1_alpha/alpha.moos");
  const size_t at = moos.find("Run = pAutoPoke");
  BOOST_REQUIRE(at != std::string::npos);
  moos.insert(moos.find('\n', at) + 1, "  Run = uClientTestApp @ NewConsole = false\n");
  moos += "\nProcessConfig = uClientTestApp\n{\n  AppTick = 1\n  iterate_sleep = " +
          std::to_string(sleep) + "\n}\n";
  const std::string path = dir + "/alpha.moos";
  std::ofstream(path) << moos;
  return path;
}

}  // namespace

BOOST_AUTO_TEST_CASE(alpha_twice_writes_the_same_log) {
  TempDir a, b;
  const Run first = runAlpha(a.path);
  const Run second = runAlpha(b.path);
  checkSameLog(first.alog, second.alog);
  std::vector<std::string> twice = kSurvey;
  twice.insert(twice.end(), kSurvey.begin(), kSurvey.end());
  checkGradedRun(readLog(first.alog, kGradedRunVars), twice, 1);
}

// About 525 s of mission. The figure is the whole launch.sh: pAntler starting nine apps, the
// mission, pMissionEval's grade, everything stopped.
BOOST_AUTO_TEST_CASE(alpha_takes_under_10_seconds) {
  TempDir dir;
  const Run r = runAlpha(dir.path);
  BOOST_TEST(r.wall < 10.0);
}

BOOST_AUTO_TEST_CASE(a_slow_app_changes_only_the_wall_time) {
  TempDir files, fast_dir, slow_dir;
  fs::create_directories(files.path + "/fast");
  fs::create_directories(files.path + "/slow");
  const Run fast = runAlpha(fast_dir.path, {"--moos=" + alphaWithSleeper(files.path + "/fast", 0)});
  // 20 ms in each of its ~525 iterations: about 10 s more, whatever else runs.
  const Run slow =
      runAlpha(slow_dir.path, {"--moos=" + alphaWithSleeper(files.path + "/slow", 0.02)});
  checkSameLog(fast.alog, slow.alog);
  BOOST_TEST(slow.wall > fast.wall + 5.0);
  // The sleeper took part: its iterations are in the log, once a simulated second.
  size_t gaps = 0;
  for (const std::string& line : maskedLog(fast.alog))
    if (line.find(" UCLIENTTESTAPP_ITER_GAP ") != std::string::npos) ++gaps;
  BOOST_TEST(gaps > 500u);
}
