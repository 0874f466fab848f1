// alogcompare on small logs written here: the report, -q, and the exit status a script
// relies on (0 same, 1 different, 2 trouble).
#include <boost/test/unit_test.hpp>
#include <fstream>
#include <string>

#include "ToolRun.h"

namespace {

// A run that deploys at `deploy`, reaches its waypoint `leg` seconds later and ends.
void writeRun(const std::filesystem::path& path, double deploy, double leg, double y = 0) {
  std::ofstream out(path);
  out << "%% LOGSTART 1000\n";
  out << "1.0 DEPLOY pHelmIvP false\n";
  out << deploy << " DEPLOY uPokeDB true\n";
  for (int k = 0; k <= 10; ++k) {
    const double t = deploy + leg * k / 10;
    out << t << " NAV_X uSimMarine " << 10 * k << "\n" << t << " NAV_Y uSimMarine " << y << "\n";
  }
  out << deploy + leg << " WPT_INDEX pHelmIvP 1\n";
  out << deploy + leg << " MISSION pHelmIvP complete\n";
}

}  // namespace

BOOST_AUTO_TEST_CASE(same_runs_exit_0_with_the_event_table) {
  ScratchDir d;
  writeRun(d.path / "a.alog", 10, 100);
  writeRun(d.path / "b.alog", 25, 101);  // later start, 1 s slower
  const ToolResult r =
      runTool("alogcompare", "a.alog b.alog --vars=DEPLOY,WPT_INDEX,MISSION", d.path);
  BOOST_TEST(r.code == 0);
  BOOST_TEST(r.out.find("Aligned on DEPLOY=true: A at 10.00, B at 25.00") != std::string::npos);
  BOOST_TEST(r.out.find("  WPT_INDEX=1") != std::string::npos);
  BOOST_TEST(r.out.find("Same within tolerances.") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(differences_exit_1_and_quiet_lists_them) {
  ScratchDir d;
  writeRun(d.path / "a.alog", 10, 100);
  writeRun(d.path / "b.alog", 10, 130, 8);  // 30% slower and 8 m north
  const ToolResult r = runTool(
      "alogcompare", "a.alog b.alog --vars=WPT_INDEX,MISSION --end=MISSION=complete -q", d.path);
  BOOST_TEST(r.code == 1);
  BOOST_TEST(r.out.find("time: WPT_INDEX=1 at 100.0 s in A, 130.0 s in B (+30.0 s") !=
             std::string::npos);
  BOOST_TEST(r.out.find("m from B's path (tolerance 5 m)") != std::string::npos);
  BOOST_TEST(r.out.find("Events") == std::string::npos);  // -q: differences only
  // Looser tolerances accept the same pair.
  const ToolResult loose =
      runTool("alogcompare", "a.alog b.alog --vars=WPT_INDEX --time_pct=40 --track_tol=10", d.path);
  BOOST_TEST(loose.code == 0);
}

BOOST_AUTO_TEST_CASE(trouble_exits_2) {
  ScratchDir d;
  writeRun(d.path / "a.alog", 10, 100);
  BOOST_TEST(runTool("alogcompare", "a.alog missing.alog --vars=X", d.path).code == 2);
  BOOST_TEST(runTool("alogcompare", "a.alog a.alog", d.path).code == 2);  // no --vars
  BOOST_TEST(runTool("alogcompare", "a.alog a.alog --vars=X --frob", d.path).code == 2);
  BOOST_TEST(runTool("alogcompare", "a.alog a.alog --vars=X --align=nothing", d.path).code == 2);
  const ToolResult help = runTool("alogcompare", "--help", d.path);
  BOOST_TEST(help.code == 0);
  BOOST_TEST(help.out.find("Usage:") != std::string::npos);
}
