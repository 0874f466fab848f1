// The tools against logs written by the original MOOS-IvP, compared with the original
// tools' outputs on the same files (../shared/fixtures/logs).
#include <boost/test/unit_test.hpp>

#include "ToolRun.h"

namespace {

const std::filesystem::path kAlpha = fixtures() / "alpha_warp10";
const std::filesystem::path kExpected = kAlpha / "tools";

}  // namespace

BOOST_AUTO_TEST_CASE(alogscan_nocolor) {
  const ToolResult r = runTool("alogscan", "alpha_warp10.alog -n", kAlpha);
  BOOST_TEST(r.code == 0);
  BOOST_TEST(r.out == readFile(kExpected / "scan_nocolor.txt"));
}

BOOST_AUTO_TEST_CASE(alogscan_appstat_with_colors) {
  const ToolResult r = runTool("alogscan", "alpha_warp10.alog --appstat", kAlpha);
  BOOST_TEST(r.code == 0);
  BOOST_TEST(r.out == readFile(kExpected / "scan_appstat.txt"));
}

BOOST_AUTO_TEST_CASE(aloggrep_to_stdout) {
  const ToolResult r = runTool("aloggrep", "alpha_warp10.alog NAV_X NAV_Y", kAlpha);
  BOOST_TEST(r.code == 0);
  BOOST_TEST(r.out == readFile(kExpected / "grep_nav.txt"));
}

BOOST_AUTO_TEST_CASE(aloggrep_to_file) {
  ScratchDir d;
  const auto out = d.path / "grep_nav.alog";
  const ToolResult r = runTool("aloggrep", "alpha_warp10.alog NAV_X NAV_Y " + out.string(), kAlpha);
  BOOST_TEST(r.code == 0);
  BOOST_TEST(readFile(out) == readFile(kExpected / "grep_nav.alog"));
  BOOST_TEST(r.out.find("Total lines retained: 1916") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(aloggrep_time_value) {
  const ToolResult r = runTool("aloggrep", "alpha_warp10.alog IVPHELM_STATE --tv -q", kAlpha);
  BOOST_TEST(r.code == 0);
  BOOST_TEST(r.out == readFile(kExpected / "grep_ivphelm_state_tv.txt"));
}

BOOST_AUTO_TEST_CASE(aloggrep_final_value_and_subpattern) {
  const ToolResult r = runTool("aloggrep", "alpha_warp10.alog MISSION --v --final", kAlpha);
  BOOST_TEST(r.out == "complete\n");
  const ToolResult s =
      runTool("aloggrep", "alpha_warp10.alog NODE_REPORT_LOCAL --v --first --subpat=mode", kAlpha);
  BOOST_TEST(s.out == "DRIVE\n");
}

BOOST_AUTO_TEST_CASE(alogclip_window) {
  ScratchDir d;
  const auto out = d.path / "clip.alog";
  const ToolResult r =
      runTool("alogclip", "alpha_warp10.alog " + out.string() + " 50 150 --verbose", kAlpha);
  BOOST_TEST(r.code == 0);
  BOOST_TEST(readFile(out) == readFile(kExpected / "clip_50_150.alog"));
  BOOST_TEST(r.out.find("Front lines clipped:    6,441") != std::string::npos);
  // An existing output is not replaced without --force unless the user says yes.
  const ToolResult again =
      runTool("alogclip", "alpha_warp10.alog " + out.string() + " 60 70", kAlpha, "n\n");
  BOOST_TEST(again.code != 0);
  BOOST_TEST(readFile(out) == readFile(kExpected / "clip_50_150.alog"));
}

BOOST_AUTO_TEST_CASE(help_and_version) {
  for (const char* tool : {"aloggrep", "alogscan", "alogclip"}) {
    const ToolResult h = runTool(tool, "--help", kAlpha);
    BOOST_TEST(h.code == 0);
    BOOST_TEST(h.out.find("Usage:") != std::string::npos);
    const ToolResult v = runTool(tool, "-v", kAlpha);
    BOOST_TEST(v.code == 0);
    BOOST_TEST(v.out.find(tool) != std::string::npos);
    const ToolResult bad = runTool(tool, "--bogus_option", kAlpha);
    BOOST_TEST(bad.code != 0);
  }
}
