// A log cut in the middle of a line (as a crash or a full disk leaves it): every tool
// processes what is readable, names the first bad line on stderr and exits non-zero.
#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "SyntheticLog.h"
#include "ToolRun.h"

namespace {

constexpr int kCompleteLines = 20000;  // lines kept whole before the cut

struct DamagedLog {
  ScratchDir dir;
  std::filesystem::path file;
  DamagedLog() {
    file = dir.path / "damaged.alog";
    std::istringstream in(syntheticAlog(600));
    std::ofstream out(file, std::ios::binary);
    std::string line;
    for (int i = 0; i < kCompleteLines && std::getline(in, line); ++i) out << line << "\n";
    std::getline(in, line);
    out << line.substr(0, line.size() / 2);  // the truncated line, no newline
  }
  std::string badLine() const { return "first bad line " + std::to_string(kCompleteLines + 1); }
};

}  // namespace

BOOST_AUTO_TEST_CASE(tools_report_first_bad_line) {
  DamagedLog log;
  const std::string f = log.file.string();
  const std::string dir = log.dir.path.string();
  const std::pair<const char*, std::string> runs[] = {
      {"aloggrep", f + " NAV_X"},
      {"alogscan", f + " -n"},
      {"alogclip", f + " 10 100"},
      {"alogrm", f + " NAV_X"},
      {"alogsort", f},
      {"alogsort", f + " --check"},
      {"alogsplit", f + " --dir=" + dir + "/split"},
      {"alogpare", f + " --markvars=WPT_INDEX --parevars=BHV_IPF"},
      {"alogiter", f},
      {"aloghelm", f + " -b"},
      {"alogcd", f},
      {"alogmhash", f + " --all"},
  };
  for (const auto& [tool, args] : runs) {
    BOOST_TEST_CONTEXT(tool) {
      const ToolResult r = runTool(tool, args, log.dir.path);
      BOOST_TEST(r.code == 1);
      BOOST_TEST(r.err.find(log.badLine()) != std::string::npos, r.err);
      if (std::string(tool) != "alogsplit") BOOST_TEST(!r.out.empty());
    }
  }
}

BOOST_AUTO_TEST_CASE(alogeval_and_alogcat_refuse_damage) {
  DamagedLog log;
  std::ofstream(log.dir.path / "c.txt") << "lead_condition = NEVER = 1\npass_condition = X = 1\n";
  const ToolResult eval = runTool("alogeval", log.file.string() + " c.txt", log.dir.path);
  BOOST_TEST(eval.code == 5);
  BOOST_TEST(eval.err.find(log.badLine()) != std::string::npos);
  const ToolResult cat = runTool(
      "alogcat", log.file.string() + " --new=" + (log.dir.path / "j.alog").string(), log.dir.path);
  BOOST_TEST(cat.code == 1);
  BOOST_TEST(cat.err.find(log.badLine()) != std::string::npos);
}

BOOST_AUTO_TEST_CASE(readable_part_is_processed) {
  DamagedLog log;
  const ToolResult r = runTool("aloggrep", log.file.string() + " NAV_X --v", log.dir.path);
  BOOST_TEST(r.code != 0);
  BOOST_TEST(std::count(r.out.begin(), r.out.end(), '\n') > 100);
}

BOOST_AUTO_TEST_CASE(missing_input_is_an_error) {
  ScratchDir d;
  const std::pair<const char*, const char*> runs[] = {{"aloggrep", "nothere.alog NAV_X"},
                                                      {"alogscan", "nothere.alog"},
                                                      {"alogclip", "nothere.alog 1 2"}};
  for (const auto& [tool, args] : runs) {
    const ToolResult r = runTool(tool, args, d.path);
    BOOST_TEST(r.code != 0);
    BOOST_TEST(r.err.find("nothere.alog") != std::string::npos);
  }
}
