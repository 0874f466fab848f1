// The original's Berta fleet mission (../shared/fixtures/missions/m2_berta) launched by its
// own `launch.sh --nogui --xlaunched` with our programs on PATH, in a network namespace of the
// test's own (the mission's ports are fixed), and operated as the original's reference runs
// were (../shared/fixtures/logs/m2_berta*/HOW.md): the shoreside's DEPLOY_ALL poke once both
// helms are parked. The verdict comes from the three .alog files.
//   - as shipped: every pShare's input white_list drops the vehicles' node reports and broker
//     pings at the shoreside, so the fleet never links (as in the original): the shoreside
//     logs no vehicle data and its DEPLOY_ALL moves nobody; poked directly, each vehicle
//     loiters around its own polygon;
//   - with the white_list removed: the brokers link, the node reports reach the shoreside,
//     DEPLOY_ALL deploys both vehicles, which loiter, and the shoreside's first loiter swap
//     (UP_LOITER_1/2 at 180 s) reaches them. (Their encounters are tests/missions' contact
//     tests' subject.)
#include <sys/wait.h>

#include <boost/test/unit_test.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include "MissionHarness.h"
#include "NetNamespace.h"

using namespace mission_test;
using moos::test::NetNamespace;
using moos::test::TestProcess;
namespace fs = std::filesystem;

namespace {

const char* kWarp = "20";

// The fixture copied to a scratch folder (viewer included: ours runs headless), optionally
// without the white_list of plugs.moos; launched, and stopped again with ktm on every way out.
struct BertaRun {
  explicit BertaRun(bool keep_white_list) : ns("berta") {
    copyFixtureMission("m2_berta", dir.path, {});
    if (!keep_white_list) {
      const fs::path plugs = fs::path(dir.path) / "plugs.moos";
      std::string text = slurp(plugs.string());
      const std::string cut =
          ", white_list=DEPLOY & MOOS_MANUAL_OVERRIDE & NODE_BROKER_ACK & "
          "APPCAST_REQ";
      const auto at = text.find(cut);
      BOOST_REQUIRE_MESSAGE(at != std::string::npos, "no white_list line in plugs.moos");
      text.erase(at, cut.size());
      std::ofstream(plugs) << text;
    }
    for (const auto& e : fs::directory_iterator(dir.path))
      if (e.path().extension() == ".sh")
        fs::permissions(e.path(), fs::perms::owner_exec, fs::perm_options::add);
    TestProcess launch("/bin/ip",
                       inNamespace("./launch.sh --nogui --xlaunched " + std::string(kWarp)));
    const auto status = launch.waitExit(60);
    BOOST_REQUIRE_MESSAGE(status && WIFEXITED(*status) && WEXITSTATUS(*status) == 0,
                          "launch.sh: " << launch.output() << launch.errorOutput());
  }
  ~BertaRun() {
    TestProcess ktm("ktm", {"--dir=" + dir.path, "--grace=5"});
    ktm.waitExit(60);
  }

  // `command` run in the mission folder, inside the namespace, with our programs first on PATH.
  std::vector<std::string> inNamespace(const std::string& command) const {
    return {"netns",
            "exec",
            ns.name(),
            "/bin/bash",
            "-c",
            "cd '" + dir.path + "' && PATH='" + env("MOOSIVP_BIN") + "':\"$PATH\" && " + command};
  }
  void poke(const std::string& community, const std::string& pairs) {
    TestProcess p("/bin/ip", inNamespace("uPokeDB targ_" + community + ".moos " + pairs));
    const auto status = p.waitExit(30);
    BOOST_REQUIRE_MESSAGE(status && WIFEXITED(*status) && WEXITSTATUS(*status) == 0,
                          "uPokeDB: " << p.output() << p.errorOutput());
  }

  // The community's log (LOG_ABE_..., XLOG_SHORESIDE_...), once pLogger has made it.
  std::string alog(const std::string& prefix) const {
    for (const auto& e : fs::recursive_directory_iterator(dir.path))
      if (e.path().extension() == ".alog" && e.path().filename().string().rfind(prefix, 0) == 0)
        return e.path().string();
    return "";
  }
  // Polls the growing log until `done` holds for its entries of `vars`, or time runs out.
  bool waitForLog(const std::string& prefix, const std::vector<std::string>& vars,
                  const std::function<bool(const std::vector<LogEntry>&)>& done, double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end) {
      const std::string path = alog(prefix);
      if (!path.empty() && done(readLog(path, vars))) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the file grows
    }
    return false;
  }
  bool parked(const std::string& prefix) {
    return waitForLog(
        prefix, {"IVPHELM_STATE"},
        [](const std::vector<LogEntry>& log) { return !log.empty() && log.back().val == "PARK"; },
        60);
  }
  bool driving(const std::string& prefix, double timeout_s) {
    return waitForLog(
        prefix, {"IVPHELM_STATE"},
        [](const std::vector<LogEntry>& log) { return !log.empty() && log.back().val == "DRIVE"; },
        timeout_s);
  }

  TempDir dir;
  NetNamespace ns;
};

std::set<std::string> reportedNames(const std::vector<LogEntry>& log) {
  std::set<std::string> names;
  for (const LogEntry& e : log)
    if (e.val.rfind("NAME=", 0) == 0) names.insert(e.val.substr(5, e.val.find(',') - 5));
  return names;
}

// The vehicle is loitering on its polygon (radius 20 around `centre`): its last 20 positions
// all within 10 m of the circle.
bool loiteringAround(const std::vector<LogEntry>& log, Point centre) {
  const std::vector<Point> t = track(log);
  if (t.size() < 20) return false;
  for (size_t i = t.size() - 20; i < t.size(); ++i)
    if (std::fabs(dist(t[i], centre) - 20) > 10) return false;
  return true;
}

const char* kDeployAll =
    "DEPLOY_ALL=true MOOS_MANUAL_OVERRIDE_ALL=false AVOID_ALL=true RETURN_ALL=false "
    "STATION_KEEP_ALL=false";

// The mission's ports are fixed: without a namespace of its own it cannot run beside others.
boost::test_tools::assertion_result namespacesAvailable(boost::unit_test::test_unit_id) {
  const std::string why = NetNamespace::unavailable();
  boost::test_tools::assertion_result result(why.empty());
  result.message() << why;
  return result;
}

}  // namespace

BOOST_AUTO_TEST_CASE(berta_as_shipped, *boost::unit_test::precondition(namespacesAvailable)) {
  BertaRun run(true);
  BOOST_REQUIRE_MESSAGE(run.parked("LOG_ABE") && run.parked("LOG_BEN"), "the helms never parked");
  run.poke("shoreside", kDeployAll);
  // Forty seconds of mission time: the brokers ping every 5 s and would have linked.
  BOOST_CHECK_MESSAGE(!run.driving("LOG_ABE", 40.0 / std::stod(kWarp)),
                      "the shoreside's DEPLOY_ALL reached abe through the white list");
  const std::string shore = run.alog("XLOG_SHORESIDE");
  BOOST_REQUIRE(!shore.empty());
  BOOST_TEST(reportedNames(readLog(shore, {"NODE_REPORT"})).empty(),
             "the shoreside heard the vehicles through its white list");
  BOOST_TEST(readLog(shore, {"NODE_BROKER_PING"}).empty());

  run.poke("abe", "DEPLOY=true MOOS_MANUAL_OVERRIDE=false AVOID=true RETURN=false");
  run.poke("ben", "DEPLOY=true MOOS_MANUAL_OVERRIDE=false AVOID=true RETURN=false");
  BOOST_CHECK(run.waitForLog(
      "LOG_ABE", {"NAV_X", "NAV_Y"},
      [](const auto& log) {
        return loiteringAround(log, {0, -75});
      },
      60));
  BOOST_CHECK(run.waitForLog(
      "LOG_BEN", {"NAV_X", "NAV_Y"},
      [](const auto& log) {
        return loiteringAround(log, {125, -50});
      },
      60));
}

BOOST_AUTO_TEST_CASE(berta_linked, *boost::unit_test::precondition(namespacesAvailable)) {
  BertaRun run(false);
  BOOST_REQUIRE_MESSAGE(run.parked("LOG_ABE") && run.parked("LOG_BEN"), "the helms never parked");
  // The node reports of both vehicles reach the shoreside once the brokers have linked.
  BOOST_REQUIRE_MESSAGE(run.waitForLog(
                            "XLOG_SHORESIDE", {"NODE_REPORT"},
                            [](const auto& log) {
                              return reportedNames(log) == std::set<std::string>{"abe", "ben"};
                            },
                            60),
                        "the shoreside never heard both vehicles");
  run.poke("shoreside", kDeployAll);
  BOOST_REQUIRE_MESSAGE(run.driving("LOG_ABE", 30) && run.driving("LOG_BEN", 30),
                        "DEPLOY_ALL did not reach both helms");
  // The first swap of loiter centres (the shoreside script's UP_LOITER_1/2 at 180 s) reaches
  // the vehicles through the shore broker's bridges.
  BOOST_CHECK(run.waitForLog(
      "LOG_ABE", {"UP_LOITER"},
      [](const auto& log) {
        return !log.empty() && log.back().val.find("center_assign=") != std::string::npos;
      },
      200.0 / std::stod(kWarp) + 30));
  BOOST_CHECK(run.waitForLog(
      "LOG_BEN", {"UP_LOITER"},
      [](const auto& log) {
        return !log.empty() && log.back().val.find("center_assign=") != std::string::npos;
      },
      30));
}
