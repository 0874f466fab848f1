#include "FleetLaunch.h"

#include <sys/wait.h>

#include <boost/test/unit_test.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "TestProcess.h"

namespace fs = std::filesystem;
using moos::test::TestProcess;

namespace mission_test {

namespace {
void runOrFail(TestProcess& p, const std::string& what, double timeout_s) {
  const auto status = p.waitExit(timeout_s);
  BOOST_REQUIRE_MESSAGE(status && WIFEXITED(*status) && WEXITSTATUS(*status) == 0,
                        what << ": " << p.output() << p.errorOutput());
}
}  // namespace

FleetLaunch::FleetLaunch(const std::string& mission, const std::string& warp,
                         const std::vector<std::string>& left_out,
                         const std::function<void(const std::string& dir)>& edit)
    : ns(mission) {
  copyFixtureMission(mission, dir.path, left_out);
  edit(dir.path);
  for (const auto& e : fs::directory_iterator(dir.path))
    if (e.path().extension() == ".sh")
      fs::permissions(e.path(), fs::perms::owner_exec, fs::perm_options::add);
  TestProcess launch("/bin/ip", inNamespace("./launch.sh --nogui --xlaunched " + warp));
  runOrFail(launch, "launch.sh", 60);
}

FleetLaunch::~FleetLaunch() { stop(); }

void FleetLaunch::stop() {
  if (stopped_) return;
  stopped_ = true;
  TestProcess ktm("ktm", {"--dir=" + dir.path, "--grace=5"});
  ktm.waitExit(60);
}

std::vector<std::string> FleetLaunch::inNamespace(const std::string& command) const {
  return {"netns",
          "exec",
          ns.name(),
          "/bin/bash",
          "-c",
          "cd '" + dir.path + "' && PATH='" + env("MOOSIVP_BIN") + "':\"$PATH\" && " + command};
}

void FleetLaunch::poke(const std::string& community, const std::string& pairs) {
  TestProcess p("/bin/ip", inNamespace("uPokeDB targ_" + community + ".moos " + pairs));
  runOrFail(p, "uPokeDB", 30);
}

std::string FleetLaunch::alog(const std::string& prefix) const {
  return findAlog(dir.path, prefix);
}

bool FleetLaunch::waitForLog(const std::string& prefix, const std::vector<std::string>& vars,
                             const std::function<bool(const std::vector<LogEntry>&)>& done,
                             double timeout_s) const {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    const std::string path = alog(prefix);
    if (!path.empty() && done(readLog(path, vars))) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the file grows
  }
  return false;
}

bool FleetLaunch::helmState(const std::string& prefix, const std::string& state,
                            double timeout_s) const {
  return waitForLog(
      prefix, {"IVPHELM_STATE"},
      [&](const std::vector<LogEntry>& log) { return !log.empty() && log.back().val == state; },
      timeout_s);
}

boost::test_tools::assertion_result namespacesAvailable(boost::unit_test::test_unit_id) {
  const std::string why = moos::test::NetNamespace::unavailable();
  boost::test_tools::assertion_result result(why.empty());
  result.message() << why;
  return result;
}

double logStart(const std::string& alog) {
  std::ifstream in(alog);
  std::string line;
  for (int i = 0; i < 10 && std::getline(in, line); ++i) {
    std::istringstream words(line);
    std::string marks, key;
    double t = 0;
    if (words >> marks >> key >> t && key == "LOGSTART") return t;
  }
  BOOST_FAIL("no LOGSTART in " << alog);
  return 0;
}

}  // namespace mission_test
