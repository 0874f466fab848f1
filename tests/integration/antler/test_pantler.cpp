// pAntler as a user runs it: a mission in a temporary folder, stand-in apps
// (fake_moos_app under several names), signals, and checks by PID that nothing is left.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <thread>

#include "PantlerFixture.h"
#include "TestProcess.h"

using moos::test::TestProcess;

using namespace antler_test;

BOOST_AUTO_TEST_CASE(launches_the_community_and_stops_it_on_sigterm) {
  Community c;
  c.writeMission(R"(ServerHost = localhost
ServerPort = 9000
MOOSTimeWarp = 1   // real time
ProcessConfig = ANTLER
{
  MSBetweenLaunches = 50
  Run = pFakeA @ NewConsole = false
  Run = pFakeB @ NewConsole = false ~ pFakeB_2
  Run = pFakeA @ NewConsole = false, ExtraProcessParams = AParams ~ pFakeA_x
  AParams = --alias=pFakeA_Standby, --foo=bar
  Run = pNoSuchApp @ NewConsole = false
  Run = pFakeB @ InhibitMOOSParams = true, ExtraProcessParams = BParams ~ nomoos
  BParams = hello, world
}
)");
  TestProcess antler("pAntler", {c.mission.string(), "--MOOSTimeWarp=10"}, c.env());
  BOOST_REQUIRE(waitFor([&] { return c.started().size() == 4; }, 10));
  BOOST_REQUIRE(antler.waitForOutput("[004] Process: pFakeB", 5));

  // The children get the `++` copy, in which the overload replaced the warp line.
  const std::string copy = c.mission.string() + "++";
  BOOST_CHECK(readFile(copy).find("\nMOOSTimeWarp = 10\n") != std::string::npos);
  BOOST_CHECK(readFile(copy).find("//MOOSTimeWarp = 1   // real time    (default)") !=
              std::string::npos);
  const std::string a = (c.bin / "pFakeA").string(), b = (c.bin / "pFakeB").string();
  BOOST_CHECK(c.argvOf("pFakeA") == Argv({a, copy, "pFakeA"}));
  BOOST_CHECK(c.argvOf("pFakeB_2") == Argv({b, copy, "pFakeB_2"}));
  BOOST_CHECK(c.argvOf("pFakeA_x") ==
              Argv({a, copy, "pFakeA_x", "--alias=pFakeA_Standby", "--foo=bar"}));
  BOOST_CHECK(c.argvOf("hello", 1) == Argv({b, "hello", "world"}));
  for (const Started& s : c.started()) BOOST_CHECK_EQUAL(s.pgid, s.pid);  // own groups

  // The missing program is named, and the others run on.
  BOOST_CHECK(antler.waitForOutput("\"pNoSuchApp\" not found", 2, true));
  BOOST_CHECK(antler.output().find(
                  "   [001] Process: pFakeA          ~ pFakeA          launched successfully") !=
              std::string::npos);
  BOOST_CHECK(antler.running());

  kill(antler.pid(), SIGTERM);
  std::optional<int> status = antler.waitExit(10);
  BOOST_REQUIRE(status);
  BOOST_CHECK(WIFEXITED(*status) && WEXITSTATUS(*status) == 0);
  for (const Started& s : c.started()) {
    BOOST_CHECK_MESSAGE(waitFor([&] { return processGone(s.pid); }, 3),
                        "child " << s.pid << " is still there");
    BOOST_CHECK(s.got_sigterm);
  }
  std::string out = antler.output();
  BOOST_CHECK(out.find("|***** Shutdown *****|\n"
                       "Signalling pFakeB [OK]\nSignalling pFakeA [OK]\n"
                       "Signalling pFakeB [OK]\nSignalling pFakeA [OK]\n"
                       "All spawned processes shutdown.\nThat was the MOOS\n") !=
              std::string::npos);
}

BOOST_AUTO_TEST_CASE(a_child_ignoring_sigterm_is_killed_after_the_grace_period) {
  Community c;
  c.writeMission(R"(ProcessConfig = ANTLER
{
  MSBetweenLaunches = 10
  TermGracePeriod = 0.5
  Run = pFakeA @ NewConsole = false, ExtraProcessParams = Stubborn ~ stubborn
  Stubborn = --ignore-term
  Run = pFakeB @ NewConsole = false
}
)");
  TestProcess antler("pAntler", {c.mission.string()}, c.env());
  BOOST_REQUIRE(waitFor([&] { return c.started().size() == 2; }, 10));
  auto t0 = std::chrono::steady_clock::now();
  kill(antler.pid(), SIGINT);
  std::optional<int> status = antler.waitExit(10);
  BOOST_REQUIRE(status);
  BOOST_CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(4));
  for (const Started& s : c.started())
    BOOST_CHECK_MESSAGE(waitFor([&] { return processGone(s.pid); }, 3),
                        "child " << s.pid << " is still there");
  BOOST_CHECK(antler.output().find("Signalling pFakeB [OK]\n"
                                   "Signalling pFakeA [KILLED after grace period]") !=
              std::string::npos);
}

BOOST_AUTO_TEST_CASE(exits_when_every_child_has_exited_and_reports_the_moosdb) {
  Community c;
  c.writeMission(
      "ProcessConfig = ANTLER\n{\n  MSBetweenLaunches = 10\n  ExecutablePath = " + c.bin.string() +
      "\n  Run = MOOSDB @ ExtraProcessParams = Soon\n  Soon = --exit-after=0.3\n"
      "  Run = pFakeA @ ExtraProcessParams = Later\n  Later = --exit-after=0.8\n}\n");
  TestProcess antler("pAntler", {c.mission.string()}, c.env());
  std::optional<int> status = antler.waitExit(10);
  BOOST_REQUIRE(status);
  BOOST_CHECK(WIFEXITED(*status) && WEXITSTATUS(*status) == 0);
  BOOST_CHECK_EQUAL(c.started().size(), 2u);
  std::string out = antler.output();
  BOOST_CHECK(out.find("   [001] Process: MOOSDB          has quit") != std::string::npos);
  BOOST_CHECK(out.find("   [002] Process: pFakeA          has quit") != std::string::npos);
  BOOST_CHECK(antler.errorOutput().find("the MOOSDB (MOOSDB) has died (exit status 3)") !=
              std::string::npos);
}

BOOST_AUTO_TEST_CASE(finds_programs_next_to_itself) {
  Community c;
  // An "installation" folder holding pAntler and an app, not on PATH.
  fs::path inst = c.root / "inst";
  fs::create_directories(inst);
  fs::copy_file(moos::test::binaryPath("pAntler"), inst / "pAntler");
  fs::create_symlink(FAKE_MOOS_APP, inst / "pSibling");
  c.writeMission("ProcessConfig = ANTLER\n{\n  MSBetweenLaunches = 10\n  Run = pSibling\n}\n");
  TestProcess antler((inst / "pAntler").string(), {c.mission.string(), "--terse"},
                     {"ANTLER_TEST_OUT=" + c.out.string()});
  BOOST_REQUIRE(waitFor([&] { return c.started().size() == 1; }, 10));
  BOOST_CHECK_EQUAL(c.started()[0].argv[0], (inst / "pSibling").string());
  BOOST_CHECK_EQUAL(antler.stop(SIGTERM, 10), 0);
  BOOST_CHECK(waitFor([&] { return processGone(c.started()[0].pid); }, 3));
  // --terse: the launch line only, no banner.
  BOOST_CHECK(antler.output().find("This is Antler") == std::string::npos);
  BOOST_CHECK(antler.output().find("launched successfully") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(filtered_form_launches_only_the_named_apps) {
  Community c;
  c.writeMission(R"(ProcessConfig = ANTLER
{
  MSBetweenLaunches = 10
  Run = pFakeA @ NewConsole = false
  Run = pFakeB @ NewConsole = false ~ pFakeB_2
  Run = pFakeA @ NewConsole = false ~ third
}
)");
  TestProcess antler("pAntler", {c.mission.string(), "third pFakeB_2"}, c.env());
  BOOST_REQUIRE(antler.waitForOutput("~ third", 10));
  BOOST_CHECK(waitFor([&] { return c.started().size() == 2; }, 5));
  BOOST_CHECK(!c.find("pFakeA"));
  // No `--` argument: the children read the mission file itself.
  BOOST_CHECK(c.argvOf("third") ==
              Argv({(c.bin / "pFakeA").string(), c.mission.string(), "third"}));
  BOOST_CHECK(!fs::exists(c.mission.string() + "++"));
  kill(antler.pid(), SIGTERM);
  BOOST_REQUIRE(antler.waitExit(10));
  for (const Started& s : c.started()) BOOST_CHECK(waitFor([&] { return processGone(s.pid); }, 3));
}

BOOST_AUTO_TEST_CASE(gentle_kill_off_and_new_console_without_a_display) {
  Community c;
  c.writeMission(
      "ProcessConfig = ANTLER\n{\n  MSBetweenLaunches = 10\n  GentleKill = false\n"
      "  Run = pFakeA @ NewConsole = true\n}\n");
  std::vector<std::string> env = c.env();
  env.push_back("DISPLAY=");
  TestProcess antler("pAntler", {c.mission.string()}, env);
  BOOST_REQUIRE(waitFor([&] { return c.started().size() == 1; }, 10));
  // Headless: the app runs without an xterm, in pAntler's own process group.
  BOOST_CHECK(c.argvOf("pFakeA") ==
              Argv({(c.bin / "pFakeA").string(), c.mission.string(), "pFakeA"}));
  BOOST_CHECK_EQUAL(c.started()[0].pgid, getpgid(antler.pid()));
  BOOST_CHECK(antler.waitForOutput("NewConsole ignored for pFakeA", 2));
  kill(antler.pid(), SIGTERM);
  BOOST_REQUIRE(antler.waitExit(10));
  BOOST_CHECK(waitFor([&] { return processGone(c.started()[0].pid); }, 3));
  BOOST_CHECK(c.started()[0].got_sigterm);
}

BOOST_AUTO_TEST_CASE(children_do_not_outlive_a_killed_pantler) {
  Community c;
  c.writeMission(
      "ProcessConfig = ANTLER\n{\n  MSBetweenLaunches = 10\n  Run = pFakeA\n  Run = pFakeB\n}\n");
  TestProcess antler("pAntler", {c.mission.string()}, c.env());
  BOOST_REQUIRE(waitFor([&] { return c.started().size() == 2; }, 10));
  kill(antler.pid(), SIGKILL);
  BOOST_REQUIRE(antler.waitExit(5));
  for (const Started& s : c.started())
    BOOST_CHECK_MESSAGE(waitFor([&] { return processGone(s.pid); }, 3),
                        "child " << s.pid << " outlived pAntler");
}

BOOST_AUTO_TEST_CASE(launches_and_stops_the_real_moosdb) {
  Community c;
  // The DB is handed its mission file explicitly and told to pick a free port, so this
  // test never collides with another DB on the machine.
  c.writeMission(
      "ServerPort = 9000\nCommunity = antlertest\nProcessConfig = ANTLER\n{\n"
      "  MSBetweenLaunches = 10\n"
      "  Run = MOOSDB @ NewConsole = false, InhibitMOOSParams = true, "
      "ExtraProcessParams = DBArgs\n"
      "  DBArgs = " +
      (c.root / "alpha.moos").string() + ", --moos_port=0\n}\n");
  TestProcess antler("pAntler", {c.mission.string()}, {});
  BOOST_REQUIRE_MESSAGE(antler.waitForOutput("listening on port", 10), antler.output()
                                                                           << antler.errorOutput());
  std::istringstream children(readFile("/proc/" + std::to_string(antler.pid()) + "/task/" +
                                       std::to_string(antler.pid()) + "/children"));
  pid_t db = 0;
  BOOST_REQUIRE(children >> db);
  kill(antler.pid(), SIGTERM);
  BOOST_REQUIRE(antler.waitExit(10));
  BOOST_CHECK(waitFor([&] { return processGone(db); }, 3));
  BOOST_CHECK(antler.output().find("Signalling MOOSDB [OK]") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(an_nsplug_templated_mission_launches) {
  Community c;
  std::ofstream(c.root / "meta_vehicle.moos") << R"(MOOSTimeWarp = $(WARP=1)
ProcessConfig = ANTLER
{
  MSBetweenLaunches = 10
  Run = pFakeA @ NewConsole = false ~ pFakeA_$(VNAME)
#ifdef GUI
  Run = pFakeB @ NewConsole = false
#endif
}
)";
  TestProcess nsplug("/bin/sh", {"-c", "cd '" + c.root.string() + "' && exec '" +
                                           moos::test::binaryPath("nsplug") +
                                           "' meta_vehicle.moos targ_abe.moos -f VNAME=abe"});
  BOOST_REQUIRE_EQUAL(nsplug.waitExit(10).value_or(-1), 0);
  const std::string targ = (c.root / "targ_abe.moos").string();
  TestProcess antler("pAntler", {targ, "--MOOSTimeWarp=5"}, c.env());
  BOOST_REQUIRE(waitFor([&] { return c.started().size() == 1; }, 10));
  BOOST_CHECK(c.argvOf("pFakeA_abe") ==
              Argv({(c.bin / "pFakeA").string(), targ + "++", "pFakeA_abe"}));
  BOOST_CHECK(readFile(targ + "++").find("\nMOOSTimeWarp = 5\n") != std::string::npos);
  BOOST_CHECK_EQUAL(antler.stop(SIGTERM, 10), 0);
  BOOST_CHECK(waitFor([&] { return processGone(c.started()[0].pid); }, 3));
}

BOOST_AUTO_TEST_CASE(command_line_and_mission_errors) {
  Community c;
  auto run = [&](const std::vector<std::string>& args) {
    TestProcess p("pAntler", args, c.env());
    std::optional<int> status = p.waitExit(10);
    BOOST_REQUIRE(status);
    BOOST_CHECK(WIFEXITED(*status));
    return std::make_pair(WEXITSTATUS(*status), p.output());
  };
  auto [status, out] = run({});
  BOOST_CHECK_EQUAL(status, 255);
  BOOST_CHECK(out.find("Usage") != std::string::npos);

  std::tie(status, out) = run({"--help"});
  BOOST_CHECK_EQUAL(status, 0);
  BOOST_CHECK(out.find("Usage") != std::string::npos);

  std::tie(status, out) = run({"a.moos", "--nogui"});
  BOOST_CHECK_EQUAL(status, 255);
  BOOST_CHECK(out.find("error incomplete overloading of parameter  --nogui=value") !=
              std::string::npos);

  std::tie(status, out) = run({(c.root / "missing.moos").string()});
  BOOST_CHECK_EQUAL(status, 255);
  BOOST_CHECK(out.find("error reading mission file") != std::string::npos);

  std::tie(status, out) = run({(c.root / "missing.moos").string(), "--MOOSTimeWarp=2"});
  BOOST_CHECK_EQUAL(status, 255);
  BOOST_CHECK(out.find("error making overloaded mission file") != std::string::npos);

  c.writeMission("ServerPort = 9000\n");
  std::tie(status, out) = run({c.mission.string()});
  BOOST_CHECK_EQUAL(status, 255);
  BOOST_CHECK(out.find("error reading antler config block from mission file") != std::string::npos);
}
