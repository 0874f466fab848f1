// pAutoPoke, pMissionHash, pMissionEval and uMayFinish against a real MOOSDB, as a headless
// mission's launch script runs them (guide ch. 65-67, 69).
#include <sys/wait.h>
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "MOOSDBProcess.h"
#include "MOOSTime.h"
#include "TestProcess.h"
#include "WireTestClient.h"

using moos::test::MOOSDBProcess;
using moos::test::TestProcess;
using moos::test::waitSubscribed;
using moos::test::WireTestClient;
namespace fs = std::filesystem;

namespace {

constexpr double kWarp = 10;

// A private folder for one case: mission file and results file live and die with it.
struct Workspace {
  fs::path dir;
  explicit Workspace(const std::string& tag) {
    dir = fs::temp_directory_path() / ("mission_control_" + tag + "_" + std::to_string(getpid()));
    fs::create_directories(dir);
  }
  ~Workspace() { fs::remove_all(dir); }
  std::string path(const std::string& name) const { return (dir / name).string(); }

  // The mission file the apps share: the DB's port and time warp, then the app blocks.
  std::string mission(const MOOSDBProcess& db, const std::string& blocks) const {
    const std::string file = path("mission.moos");
    std::ofstream(file) << "ServerHost = 127.0.0.1\nServerPort = " << db.port()
                        << "\nCommunity = shoreside\nMOOSTimeWarp = " << kWarp
                        << "\nTERM_REPORTING = false\n\n"
                        << blocks;
    return file;
  }
};

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

MOOSDBProcess startDB() { return MOOSDBProcess({"--moos_time_warp=" + std::to_string(kWarp)}); }

int exitCode(TestProcess& p, double timeout_s) {
  auto status = p.waitExit(timeout_s);
  if (!status) return -1;
  return WIFEXITED(*status) ? WEXITSTATUS(*status) : -2;
}

// The first posting of `var` a fresh subscriber sees within `timeout_s` (the DB hands a new
// subscriber the current value), or a message of type MOOS_NOT_SET.
CMOOSMsg waitFor(WireTestClient& c, const std::string& var, double timeout_s) {
  c.registerVar(var);
  for (const CMOOSMsg& m :
       c.collect([&](const CMOOSMsg& m) { return m.GetKey() == var; }, timeout_s))
    if (m.GetKey() == var) return m;
  return {};
}

// The probes stamp their posts with this process's clock; warped like the apps', so mail
// the apps sort by time keeps the order in which the test posted it.
struct WarpedClock {
  WarpedClock() { SetMOOSTimeWarp(kWarp); }
};
BOOST_TEST_GLOBAL_FIXTURE(WarpedClock);

}  // namespace

BOOST_AUTO_TEST_CASE(pautopoke_pokes_once_the_required_app_is_connected) {
  MOOSDBProcess db = startDB();
  Workspace ws("autopoke");
  const std::string mission = ws.mission(db,
                                         "ProcessConfig = pAutoPoke\n{\n  AppTick = 10\n"
                                         "  flag = DEPLOY = true\n  flag = RETURN = false\n"
                                         "  flag = LOITER_IX = 2\n  required_apps = pHelmIvP\n}\n");
  TestProcess poke("pAutoPoke", {mission});

  WireTestClient early(db.port());
  early.handshake("uEarlyReader");
  // Several DB_RWSUMMARY rounds (every 0.2 s at warp 10) without the app: no poke.
  BOOST_TEST(waitFor(early, "DEPLOY", 1.5).GetKey().empty());

  WireTestClient helm(db.port());
  helm.handshake("pHelmIvP");
  const CMOOSMsg deploy = waitFor(helm, "DEPLOY", 10);
  BOOST_REQUIRE_EQUAL(deploy.GetKey(), "DEPLOY");
  BOOST_TEST(deploy.GetString() == "true");
  BOOST_TEST(deploy.GetSource() == "pAutoPoke");
  const CMOOSMsg ix = waitFor(helm, "LOITER_IX", 5);
  BOOST_TEST(ix.IsDouble());
  BOOST_TEST(ix.GetDouble() == 2.0);
  BOOST_TEST(waitFor(helm, "RETURN", 5).GetString() == "false");
  BOOST_TEST(poke.running());
}

BOOST_AUTO_TEST_CASE(pautopoke_waits_for_the_node_count) {
  MOOSDBProcess db = startDB();
  Workspace ws("nodes");
  const std::string mission = ws.mission(
      db, "ProcessConfig = pAutoPoke\n{\n  flag = DEPLOY_ALL = true\n  required_nodes = 2\n}\n");
  TestProcess poke("pAutoPoke", {mission});
  WireTestClient broker(db.port());
  broker.handshake("uFldShoreBroker");
  broker.notify("UFSB_NODE_COUNT", 1.0);
  BOOST_TEST(waitFor(broker, "DEPLOY_ALL", 1.5).GetKey().empty());
  broker.notify("UFSB_NODE_COUNT", 2.0);
  BOOST_TEST(waitFor(broker, "DEPLOY_ALL", 10).GetString() == "true");
}

BOOST_AUTO_TEST_CASE(headless_mission_passes_writes_results_and_umayfinish_returns_0) {
  MOOSDBProcess db = startDB();
  Workspace ws("pass");
  const std::string results = ws.path("results.txt");
  const std::string mission =
      ws.mission(db,
                 "ProcessConfig = pMissionHash\n{\n  mhash_short_var = MHASH_SHORT\n}\n\n"
                 "ProcessConfig = pAutoPoke\n{\n  flag = DEPLOY = true\n}\n\n"
                 "ProcessConfig = pMissionEval\n{\n  AppTick = 10\n"
                 "  lead_condition = ARRIVED = true\n  pass_condition = DEPLOY = true\n"
                 "  pass_condition = ODOMETRY < 1500\n  fail_condition = COLLISIONS > 0\n"
                 "  mission_form = alpha\n  mission_mod = headless\n  report_file = " +
                     results +
                     "\n"
                     "  report_line_format = csp\n"
                     "  report_column = form=$[MISSION_FORM]\n  report_column = mmod=$[MMOD]\n"
                     "  report_column = grade=$[GRADE]\n  report_column = odometry=$[ODOMETRY]\n"
                     "  report_column = mhash=$[MHASH_LSHORT]\n"
                     "  pass_flag = RESULT = success\n  fail_flag = RESULT = failed\n"
                     "  result_flag = MISSION_EVALUATED = true\n}\n\n"
                     "ProcessConfig = uMayFinish\n{\n  max_db_uptime = 3600\n}\n");

  TestProcess hash("pMissionHash", {mission});
  WireTestClient probe(db.port());
  probe.handshake("uProbe");
  const CMOOSMsg mhash = waitFor(probe, "MISSION_HASH", 10);
  BOOST_REQUIRE(std::regex_match(mhash.GetString(),
                                 std::regex(R"(mhash=\d{6}-\d{4}[A-Z]-[A-Z]{4}-[A-Z]{4},utc=.*)")));
  const std::string lshort = mhash.GetString().substr(17, 11);  // "B-MEEK-EROS"
  BOOST_TEST(waitFor(probe, "MHASH_SHORT", 5).GetString() == lshort.substr(2));

  TestProcess eval("pMissionEval", {mission});
  TestProcess poke("pAutoPoke", {mission});
  TestProcess finish("uMayFinish", {mission});
  BOOST_REQUIRE(waitSubscribed(db, "pMissionEval", "ARRIVED", 10));
  BOOST_REQUIRE(waitSubscribed(db, "uMayFinish", "MISSION_EVALUATED", 10));
  BOOST_REQUIRE_EQUAL(waitFor(probe, "DEPLOY", 10).GetString(), "true");

  probe.notify("ODOMETRY", 1200.0);
  probe.notify("COLLISIONS", 0.0);
  BOOST_TEST(finish.running());  // nothing says the mission is over yet
  probe.notify("ARRIVED", "true");

  BOOST_TEST(exitCode(finish, 15) == 0);
  BOOST_TEST(readFile(results) ==
             "form=alpha, mmod=headless, grade=pass, odometry=1200, mhash=" + lshort + "\n");
  BOOST_TEST(waitFor(probe, "RESULT", 5).GetString() == "success");
  BOOST_TEST(waitFor(probe, "MISSION_RESULT", 5).GetString() == "pass");
  BOOST_TEST(waitFor(probe, "MISSION_LCHECK_STAT", 5).GetString() == "pass");
}

BOOST_AUTO_TEST_CASE(failed_mission_is_graded_fail) {
  MOOSDBProcess db = startDB();
  Workspace ws("fail");
  const std::string results = ws.path("results.log");
  const std::string mission = ws.mission(
      db,
      "ProcessConfig = pMissionEval\n{\n  AppTick = 10\n"
      "  lead_condition = ARRIVED = true\n  fail_condition = COLLISIONS > 0\n"
      "  report_file = " +
          results +
          "\n  report_column = grade=$[GRADE]\n"
          "  report_column = hits=$[COLLISIONS]\n}\n\n"
          "ProcessConfig = uMayFinish\n{\n  finish_var = MISSION_RESULT\n  finish_val = fail\n}\n");
  TestProcess eval("pMissionEval", {mission});
  TestProcess finish("uMayFinish", {mission});
  BOOST_REQUIRE(waitSubscribed(db, "pMissionEval", "ARRIVED", 10));
  BOOST_REQUIRE(waitSubscribed(db, "uMayFinish", "MISSION_RESULT", 10));
  WireTestClient probe(db.port());
  probe.handshake("uProbe");
  probe.notify("COLLISIONS", 2.0);
  probe.notify("ARRIVED", "true");
  BOOST_TEST(exitCode(finish, 15) == 0);
  BOOST_TEST(readFile(results) == "grade=fail hits=2\n");
  BOOST_TEST(waitFor(probe, "MISSION_EVALUATED", 5).GetString() == "true");
}

BOOST_AUTO_TEST_CASE(umayfinish_returns_1_once_db_uptime_passes_max_time) {
  MOOSDBProcess db = startDB();
  Workspace ws("timeout");
  const std::string mission = ws.mission(db, "ProcessConfig = uMayFinish\n{\n}\n");
  // 4 s of DB time is 0.4 s of wall time at warp 10.
  TestProcess finish("uMayFinish", {mission, "--max_time=4"});
  BOOST_TEST(exitCode(finish, 15) == 1);
  TestProcess configured("uMayFinish", {ws.mission(db,
                                                   "ProcessConfig = uMayFinish\n{\n"
                                                   "  max_db_uptime = 4\n}\n")});
  BOOST_TEST(exitCode(configured, 15) == 1);
}

BOOST_AUTO_TEST_CASE(umayfinish_other_exit_codes) {
  MOOSDBProcess db = startDB();
  Workspace ws("codes");
  const std::string mission = ws.mission(db, "ProcessConfig = uMayFinish\n{\n}\n");
  TestProcess waiting("uMayFinish", {mission});
  BOOST_REQUIRE(waitSubscribed(db, "uMayFinish", "MISSION_EVALUATED", 10));
  BOOST_TEST(exitCode(waiting, 0.5) == -1);                // still waiting
  BOOST_TEST(WEXITSTATUS(waiting.stop(SIGTERM, 5)) == 2);  // interrupted before finishing

  TestProcess no_mission("uMayFinish", {});
  BOOST_TEST(exitCode(no_mission, 10) == 3);
  TestProcess help("uMayFinish", {"--help"});
  BOOST_TEST(exitCode(help, 10) == 0);
  BOOST_TEST(help.output().find("--max_time") != std::string::npos);
}
