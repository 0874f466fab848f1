// The rest of the toolbox run as a user runs it, on the fixture logs written by the
// original MOOS-IvP (no original outputs exist for these tools, so the checks are the
// documented behaviour).
#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <sstream>
#include <vector>

#include "ToolRun.h"

namespace fs = std::filesystem;

namespace {

const fs::path kAlphaDir = fixtures() / "alpha_warp10";
const std::string kAlpha = (kAlphaDir / "alpha_warp10.alog").string();
const std::string kEarly =
    (fixtures() / "alpha_early_return" / "alpha_warp40_early_return.alog").string();

std::vector<std::string> dataLines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != '%') out.push_back(line);
  }
  return out;
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

BOOST_AUTO_TEST_CASE(alogrm_is_the_complement_of_aloggrep) {
  ScratchDir d;
  const ToolResult rm =
      runTool("alogrm", kAlpha + " NAV_* " + (d.path / "rm.alog").string(), d.path);
  BOOST_TEST(rm.code == 0);
  BOOST_TEST(rm.out.find("   Total lines deleted: ") != std::string::npos);
  const ToolResult grep = runTool("aloggrep", kAlpha + " NAV_* --no_report", d.path);
  const auto kept = dataLines(readFile(d.path / "rm.alog"));
  BOOST_TEST(kept.size() + dataLines(grep.out).size() == 64522u);
  BOOST_TEST(std::none_of(kept.begin(), kept.end(), [](const std::string& l) {
    std::istringstream in(l);
    std::string time, var;
    in >> time >> var;
    return var.rfind("NAV_", 0) == 0;
  }));
  const ToolResult nonum = runTool("alogrm", kAlpha + " --nonum", d.path);
  BOOST_TEST(nonum.out.find("NAV_X  ") == std::string::npos);
}

BOOST_AUTO_TEST_CASE(alogsort_orders_all_but_the_far_stragglers) {
  ScratchDir d;
  const std::string out = (d.path / "sorted.alog").string();
  BOOST_TEST(runTool("alogsort", kAlpha + " " + out, d.path).code == 0);
  const ToolResult check = runTool("alogsort", out + " --check", d.path);
  // Only entries re-sent more than the cache's 1000 entries late stay out of order.
  BOOST_TEST(count(check.out, "Out-of-order") == 5u);
  auto before = dataLines(readFile(kAlpha)), after = dataLines(readFile(out));
  // Identical lines of equal time are written once; nothing else is lost.
  std::sort(before.begin(), before.end());
  before.erase(std::unique(before.begin(), before.end()), before.end());
  std::sort(after.begin(), after.end());
  BOOST_TEST(std::includes(after.begin(), after.end(), before.begin(), before.end()));
}

BOOST_AUTO_TEST_CASE(alogcat_joins_in_logstart_order) {
  ScratchDir d;
  const std::string out = (d.path / "joined.alog").string();
  const ToolResult r =
      runTool("alogcat", kEarly + " " + kAlpha + " --new=" + out + " --verbose", d.path);
  BOOST_TEST(r.code == 0);
  BOOST_TEST(r.out.find("Processing file: " + kAlpha) < r.out.find("Processing file: " + kEarly));
  const std::string joined = readFile(out);
  BOOST_TEST(joined.find("17972247333.25286") != std::string::npos);  // the earlier header
  BOOST_TEST(count(joined, "%% LOGSTART") == 1u);
  // Again without --force: the existing output stays untouched.
  BOOST_TEST(runTool("alogcat", kAlpha + " --new=" + out, d.path, "n\n").code != 0);
  // A log overlapping itself cannot be joined.
  BOOST_TEST(
      runTool("alogcat", kAlpha + " " + kAlpha + " --new=" + (d.path / "x.alog").string(), d.path)
          .code != 0);
  BOOST_TEST(!fs::exists(d.path / "x.alog"));
}

BOOST_AUTO_TEST_CASE(alogsplit_writes_klogs) {
  ScratchDir d;
  const fs::path dir = d.path / "split";
  const ToolResult r =
      runTool("alogsplit", kAlpha + " --dir=" + dir.string() + " --max_fptrs=7", d.path);
  BOOST_TEST(r.code == 0);
  BOOST_TEST(dataLines(readFile(dir / "NAV_X.klog")).size() == 958u);
  BOOST_TEST(fs::exists(dir / "BHV_IPF_waypt_survey.klog"));
  BOOST_TEST(fs::exists(dir / "summary.klog"));
  // Not overwritten when it exists.
  const ToolResult again = runTool("alogsplit", kAlpha + " --dir=" + dir.string(), d.path);
  BOOST_TEST(again.code == 0);
  BOOST_TEST(again.err.find("already exists") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(alogpare_keeps_windows_around_marks) {
  ScratchDir d;
  const std::string out = (d.path / "pared.alog").string();
  const ToolResult r =
      runTool("alogpare",
              kAlpha + " " + out +
                  " --markvars=WPT_INDEX --parevars=BHV_IPF --hitvars=DB_* --pare_window=10",
              d.path);
  BOOST_TEST(r.code == 0);
  const auto kept = dataLines(readFile(out));
  BOOST_TEST(kept.size() < 64522u);
  BOOST_TEST(std::none_of(kept.begin(), kept.end(), [](const std::string& l) {
    return l.find(" DB_QOS ") != std::string::npos;
  }));
}

BOOST_AUTO_TEST_CASE(aloghelm_reports) {
  const ToolResult life = runTool("aloghelm", kAlpha + " --life --nocolor", kAlphaDir);
  BOOST_TEST(life.code == 0);
  BOOST_TEST(life.out.find("11 life events.") != std::string::npos);
  const ToolResult bhvs =
      runTool("aloghelm", kAlpha + " -b --watch=waypt_return MISSION --nocolor", kAlphaDir);
  BOOST_TEST(bhvs.out.find("378.23441    (1470) Active:    waypt_return             CHANGE") !=
             std::string::npos);
  BOOST_TEST(bhvs.out.find("455.88725       MISSION              pHelmIvP:1779:waypt_return "
                           "complete \n") != std::string::npos);
  // Both reports at once (this log posts no modes, so the behavior blocks come alone).
  const ToolResult both = runTool("aloghelm", kAlpha + " --bhvs --modes --nocolor", kAlphaDir);
  BOOST_TEST(count(both.out, " -\n") == 5u);
}

BOOST_AUTO_TEST_CASE(alogiter_alogmhash_alogcd) {
  const ToolResult iter = runTool("alogiter", kAlpha, kAlphaDir);
  BOOST_TEST(iter.code == 0);
  BOOST_TEST(iter.out.find("Mission Summmary") != std::string::npos);
  const ToolResult mhash = runTool("alogmhash", kAlpha + " --all", kAlphaDir);
  BOOST_TEST(mhash.code == 0);
  BOOST_TEST(mhash.out.find(",name=alpha,") != std::string::npos);
  BOOST_TEST(mhash.out.find("xhash=ALPHA-477S-") != std::string::npos);
  const ToolResult terse = runTool("alogmhash", kAlpha + " -n -t", kAlphaDir);
  BOOST_TEST(terse.out == "alpha");
  // No encounters in the Alpha mission: return value 3.
  BOOST_TEST(runTool("alogcd", kAlpha, kAlphaDir).code == 3);
}

BOOST_AUTO_TEST_CASE(alogeval_return_codes) {
  ScratchDir d;
  std::ofstream(d.path / "pass.txt")
      << "lead_condition = DEPLOY = true\npass_condition = IVPHELM_STATE = PARK\n";
  std::ofstream(d.path / "fail.txt")
      << "lead_condition = DEPLOY = true\npass_condition = IVPHELM_STATE = DRIVE\n";
  std::ofstream(d.path / "bad.txt") << "lead_condition = (DEPLOY = true\n";
  const ToolResult pass = runTool("alogeval", kAlpha + " pass.txt --verbose", d.path);
  BOOST_TEST(pass.code == 0);
  BOOST_TEST(pass.out.find("Result: pass=true") != std::string::npos);
  BOOST_TEST(runTool("alogeval", kAlpha + " --testfile=fail.txt", d.path).code == 1);
  BOOST_TEST(runTool("alogeval", kAlpha + " pass.txt --bogus", d.path).code == 2);
  BOOST_TEST(runTool("alogeval", "missing.alog pass.txt", d.path).code == 3);
  BOOST_TEST(runTool("alogeval", kAlpha + " missing.txt", d.path).code == 4);
  BOOST_TEST(runTool("alogeval", kAlpha + " bad.txt", d.path).code == 5);
}
