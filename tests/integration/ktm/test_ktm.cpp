// ktm as a user runs it, with two MOOS runs of the same user in two folders (and a
// bystander in the first): it stops the run of its folder, apps and pAntler, and leaves the
// other run and the bystander alone. Also its dry run and stopping one app by name.
#include <sys/wait.h>

#include <boost/test/unit_test.hpp>
#include <fstream>

#include "MBUtils.h"
#include "MissionHarness.h"
#include "TestProcess.h"

using moos::test::TestProcess;
using namespace mission_test;

namespace {

struct Run {
  TempDir dir;
  int port = freePort();
  std::unique_ptr<TestProcess> antler;
  std::unique_ptr<moos::test::WireTestClient> watcher;
  explicit Run(const std::string& community) {
    std::ofstream(dir.path + "/m.moos")
        << "ServerHost = localhost\nServerPort = 9000\nCommunity = x\nTERM_REPORTING = false\n"
        << "ProcessConfig = ANTLER\n{\n  MSBetweenLaunches = 100\n"
        << "  Run = MOOSDB @ NewConsole = false\n  Run = uProcessWatch @ NewConsole = false\n}\n";
    antler = startAntler(dir.path, "m.moos", "1", port, community);
    watcher = connectTo(port, "ktm_test_watcher");
    watcher->registerVar("DB_CLIENTS");
    BOOST_REQUIRE_MESSAGE(clientsAre(true), "uProcessWatch never joined the DB on " << port);
  }
  ~Run() { StopGuard{*antler}; }
  // Waits for DB_CLIENTS to list uProcessWatch (or not).
  bool clientsAre(bool with_watch, double timeout_s = 20) {
    return waitFor(
        *watcher,
        [&](const CMOOSMsg& m) {
          return m.GetKey() == "DB_CLIENTS" &&
                 strContains(m.GetString(), "uProcessWatch") == with_watch;
        },
        timeout_s);
  }
};

// ktm run in `folder` (its working folder), with `args`.
std::string ktm(const std::string& folder, const std::string& args, int* code = nullptr) {
  TestProcess p("/bin/sh", {"-c", "cd '" + folder + "' && exec '" + moos::test::binaryPath("ktm") +
                                      "' " + args});
  auto status = p.waitExit(60);
  BOOST_REQUIRE(status);
  if (code) *code = WIFEXITED(*status) ? WEXITSTATUS(*status) : -1;
  return p.output() + p.errorOutput();
}

}  // namespace

BOOST_AUTO_TEST_CASE(stops_the_run_of_its_folder_and_leaves_the_other_alone) {
  Run a("ktm_a_" + std::to_string(getpid()));
  Run b("ktm_b_" + std::to_string(getpid()));
  // A bystander in A's folder: a shell with the mission file as an argument.
  TestProcess bystander("/bin/sh",
                        {"-c", "cd '" + a.dir.path + "' && exec sh -c 'sleep 120' m.moos"});

  // The dry run lists A's processes and stops nothing.
  int code = -1;
  std::string out = ktm(a.dir.path, "--dry-run", &code);
  BOOST_TEST(code == 0);
  BOOST_TEST(strContains(out, "would stop 3 process(es)"), out);
  for (const char* name : {"pAntler(", "MOOSDB(", "uProcessWatch("})
    BOOST_TEST(strContains(out, name), out);
  BOOST_TEST(a.antler->running());

  // By name: only A's uProcessWatch.
  out = ktm(b.dir.path, "--dir=" + a.dir.path + " uProcessWatch", &code);
  BOOST_TEST(code == 0, out);
  BOOST_TEST(strContains(out, "stopping 1 process(es)"), out);
  BOOST_TEST(a.clientsAre(false));
  BOOST_TEST(a.antler->running());  // its pAntler was not named

  // The whole run of A, from A's folder.
  out = ktm(a.dir.path, "", &code);
  BOOST_TEST(code == 0, out);
  BOOST_TEST(strContains(out, "stopping 2 process(es)"), out);
  BOOST_TEST(a.antler->waitExit(15).has_value());
  BOOST_TEST(ktm(a.dir.path, "").find("no MOOS processes of yours") != std::string::npos);

  // B and the bystander carry on.
  BOOST_TEST(b.antler->running());
  BOOST_TEST(b.clientsAre(true));
  BOOST_TEST(bystander.running());
}
