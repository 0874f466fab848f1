// pMissionMatrix on the original's Berta fleet (../shared/fixtures/missions/m2_berta) as its
// own launch.sh --xlaunched --nogui runs it: two runs at once, each in a network namespace of
// its own (the fleet's ports are fixed), polled with uQueryDB until DB_UPTIME passes 40, then
// stopped with ktm: both finish, both leave their three communities' logs, nothing is left.
#include <sys/wait.h>

#include <boost/test/unit_test.hpp>
#include <filesystem>

#include "MissionHarness.h"
#include "RunLaunch.h"

using namespace mission_test;
namespace fs = std::filesystem;

BOOST_AUTO_TEST_CASE(two_bertas_side_by_side) {
  if (const std::string why = isolationUnavailable(); !why.empty()) {
    BOOST_TEST_MESSAGE("skipped: " << why);
    return;
  }
  TempDir out;
  moos::test::TestProcess matrix(
      "pMissionMatrix",
      {fixtureDir("m2_berta"), "--arg=10", "--runs=2", "--jobs=2", "--finish=DB_UPTIME > 40",
       "--timeout=120", "--out=" + out.path, "--no_progress"});
  auto status = matrix.waitExit(280);
  BOOST_REQUIRE_MESSAGE(status.has_value(), "the matrix did not end: " << matrix.output());
  BOOST_TEST_MESSAGE(matrix.output());
  BOOST_TEST(WEXITSTATUS(*status) == 0);  // finished, with nothing that grades Berta
  const std::string summary = slurp(out.path + "/summary.txt");
  BOOST_TEST(summary.find("2 runs: 0 pass, 2 finished ungraded") != std::string::npos, summary);
  for (const char* run : {"run_001", "run_002"}) {
    size_t logs = 0;
    for (const auto& e : fs::recursive_directory_iterator(out.path + "/" + run + "/mission"))
      logs += e.path().extension() == ".alog";
    BOOST_TEST(logs == 3u, run << ": " << logs << " logs");
    BOOST_TEST(slurp(out.path + "/" + run + "/ktm.log").find("ktm: stopping") != std::string::npos);
  }
}
