// pMissionMatrix on our Alpha (docs/pmissionmatrix.md): 8 lock-step runs, 4 at a time, half
// with a time limit they cannot meet; every run in its own folder and on its own port, the
// passing ones graded pass with identical logs, the others shown as failed, the table right.
#include <sys/wait.h>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "MissionHarness.h"

using namespace mission_test;
namespace fs = std::filesystem;

namespace {

std::vector<std::vector<std::string>> csvRows(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

std::string logBody(const std::string& alog) {
  // From the first entry on (the header names the folder and its date).
  const std::string text = slurp(alog);
  std::string out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("%%", 0) != 0 && line.find("LOGGER_DIRECTORY") == std::string::npos &&
        line.find("_PID ") == std::string::npos)
      out += line + "\n";
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(eight_alphas_four_at_a_time) {
  TempDir out;
  moos::test::TestProcess matrix(
      "pMissionMatrix",
      {sourceDir() + "/missions/s1_alpha", "--runs=4", "--jobs=4", "--arg=--lockstep",
       "--arg=--community=alpha", "--vary=--max_time=1500|--max_time=100", "--out=" + out.path,
       "--no_progress"});
  auto status = matrix.waitExit(280);
  BOOST_REQUIRE_MESSAGE(status.has_value(), "the matrix did not end: " << matrix.output());
  BOOST_TEST(WEXITSTATUS(*status) == 1);  // some runs failed
  BOOST_TEST_MESSAGE(matrix.output());

  const auto rows = csvRows(out.path + "/results.csv");
  BOOST_REQUIRE(rows.size() == 9u);
  const auto& head = rows[0];
  auto col = [&](const std::string& name) {
    return static_cast<size_t>(std::find(head.begin(), head.end(), name) - head.begin());
  };
  std::set<std::string> dirs, ports;
  std::string first_log;
  for (size_t i = 1; i < rows.size(); ++i) {
    const auto& r = rows[i];
    BOOST_REQUIRE(r.size() == head.size());
    BOOST_TEST(r[col("run")] == std::to_string(i));
    const bool limited = r[col("args")].find("--max_time=100") != std::string::npos;
    BOOST_TEST((i <= 4) != limited);  // the first dimension's first value first
    dirs.insert(r[col("dir")]);
    std::smatch m;
    const std::string log = slurp(r[col("dir")] + "/run.log");
    BOOST_REQUIRE(std::regex_search(log, m, std::regex("port=([0-9]+)")));
    ports.insert(m[1]);
    if (!limited) {
      BOOST_TEST(r[col("status")] == "pass");
      BOOST_TEST(r[col("report:grade")] == "pass");
      BOOST_TEST(r[col("MISSION_RESULT")] == "pass");
      BOOST_TEST(std::stod(r[col("sim_s")]) > 500.0);
      // None interfered: every passing run logged the very same mission.
      const std::string body = logBody(findAlog(r[col("dir")]));
      if (first_log.empty()) first_log = body;
      BOOST_TEST((body == first_log), "run " << i << "'s log differs from run 1's");
    } else {
      BOOST_TEST(r[col("status")] == "fail");
      BOOST_TEST(r[col("finish")] == "timed_out");
      BOOST_TEST(r[col("grade")] == "none");
      BOOST_TEST(std::stod(r[col("sim_s")]) < 110.0);
    }
  }
  BOOST_TEST(dirs.size() == 8u);
  BOOST_TEST(ports.size() == 8u);
  const std::string summary = slurp(out.path + "/summary.txt");
  BOOST_TEST(summary.find("8 runs: 4 pass, 0 finished ungraded, 4 fail, 0 timeout, 0 error") !=
                 std::string::npos,
             summary);
}
