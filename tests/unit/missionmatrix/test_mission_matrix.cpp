// pMissionMatrix's pieces: alternatives and the grid, the command line, what a run came to
// (from a run folder written here), the CSV and summary, the progress line, and the runner
// on stand-in missions: K at a time, a failing run shown as failed, the timeout.
#include <sys/stat.h>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>

#include "MatrixRunner.h"
#include "ProgressBar.h"
#include "ResultTable.h"
#include "RunOutcome.h"

namespace fs = std::filesystem;

namespace {

struct TempDir {
  TempDir() {
    char tmpl[] = "/tmp/matrix_test.XXXXXX";
    path = ::mkdtemp(tmpl);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string path;
};

void write(const std::string& path, const std::string& text, bool exec = false) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path) << text;
  if (exec) ::chmod(path.c_str(), 0755);
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

BOOST_AUTO_TEST_CASE(alternatives_expand_ranges_and_lists) {
  using V = std::vector<std::string>;
  BOOST_TEST(expandAlternatives("a|b| c ") == (V{"a", "b", "c"}));
  BOOST_TEST(expandAlternatives("--seed={1..3}") == (V{"--seed=1", "--seed=2", "--seed=3"}));
  BOOST_TEST(expandAlternatives("--x={3..1}") == (V{"--x=3", "--x=2", "--x=1"}));
  BOOST_TEST(expandAlternatives("--spd={1,1.5}|") == (V{"--spd=1", "--spd=1.5", ""}));
  BOOST_TEST(expandAlternatives("{1..2}{a,b}") == (V{"1a", "1b", "2a", "2b"}));
  BOOST_TEST(expandAlternatives("--seed={rep}") == (V{"--seed={rep}"}));
  BOOST_TEST(splitArgs(" --amt=2  --rand ") == (V{"--amt=2", "--rand"}));
}

BOOST_AUTO_TEST_CASE(the_command_line) {
  std::string error;
  bool help = false;
  auto o = parseMatrixCommandLine({"m1", "-n", "3", "--jobs=4", "--arg=--lockstep", "--vary=a|b",
                                   "--var=NAV_X", "--timeout=60", "--out=/x", "m2"},
                                  error, help);
  BOOST_REQUIRE_MESSAGE(o, error);
  BOOST_TEST(o->missions == (std::vector<std::string>{"m1", "m2"}));
  BOOST_TEST(o->runs == 3);
  BOOST_TEST(o->jobs == 4);
  BOOST_TEST(o->dims.size() == 1u);
  BOOST_TEST(o->vars == std::vector<std::string>{"NAV_X"});
  BOOST_TEST(!parseMatrixCommandLine({"m", "--jobs=0"}, error, help));
  BOOST_TEST(error == "bad --jobs value \"0\"");
  BOOST_TEST(!parseMatrixCommandLine({"--runs=2"}, error, help));
  BOOST_TEST(!parseMatrixCommandLine({"m", "--bogus"}, error, help));
  parseMatrixCommandLine({"--help"}, error, help);
  BOOST_TEST(help);
}

BOOST_AUTO_TEST_CASE(the_plan_is_every_mission_by_every_cell_by_the_runs) {
  MatrixOptions o;
  o.runs = 2;
  o.out = "/out";
  o.args = {"--lockstep --seed={run}"};
  o.dims = {{"--a=1", "--a=2"}, {"", "-x"}};
  const std::vector<MatrixMission> missions(2);
  const auto plan = planRuns(missions, o);
  BOOST_REQUIRE(plan.size() == 16u);
  BOOST_TEST(plan[0].dir == "/out/run_001");
  BOOST_TEST(plan[0].args == (std::vector<std::string>{"--lockstep", "--seed=1", "--a=1"}));
  BOOST_TEST(plan[1].rep == 2);
  BOOST_TEST(plan[2].cell == "--a=1 -x");
  BOOST_TEST(plan[4].cell == "--a=2");
  BOOST_TEST(plan[15].mission == 1u);
  BOOST_TEST(plan[15].args.back() == "-x");
  BOOST_TEST(plan[15].args[1] == "--seed=16");
}

BOOST_AUTO_TEST_CASE(ours_or_the_originals_by_their_launch_script) {
  TempDir d;
  write(d.path + "/ours/launch.sh", "exec ../launch_mission.sh x.moos \"$@\"\n", true);
  write(d.path + "/orig/launch.sh", "pAntler targ.moos &\n", true);
  std::string error;
  auto ours = inspectMission(d.path + "/ours", error);
  auto orig = inspectMission(d.path + "/orig/", error);
  BOOST_REQUIRE(ours);
  BOOST_REQUIRE(orig);
  BOOST_TEST(ours->ours);
  BOOST_TEST(!orig->ours);
  BOOST_TEST(orig->name == "orig");
  BOOST_TEST(!inspectMission(d.path, error));
  BOOST_TEST(error.find("no launch.sh") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(an_outcome_from_what_the_run_left) {
  TempDir d;
  write(d.path + "/results.txt",
        "form=alpha grade=fail\nform=alpha grade=pass mhash=A-B wall=51.5\n");
  write(d.path + "/LOG/x.alog",
        "%% LOGSTART 100\n0.5 DEPLOY pAutoPoke true \n520.25 MISSION_RESULT pMissionEval pass \n"
        "521.0 NAV_X uSimMarineV22 1.5 \n");
  const auto o = readOutcome(d.path, "dir=x port=1\ndir=x grade=pass finish=evaluated\n", 0, false,
                             12.5, {"NAV_X"});
  BOOST_TEST(o.status == "pass");
  BOOST_TEST(o.grade == "pass");
  BOOST_TEST(o.finish == "evaluated");
  BOOST_REQUIRE(o.sim_time);
  BOOST_TEST(*o.sim_time == 521.0);
  BOOST_TEST(o.vars.at("MISSION_RESULT") == "pass");
  BOOST_TEST(o.vars.at("NAV_X") == "1.5");
  BOOST_TEST(o.report.size() == 4u);
  BOOST_TEST(o.report[2].second == "A-B");

  TempDir none;
  BOOST_TEST(readOutcome(none.path, "grade=none finish=timed_out", 2, false, 1, {}).status ==
             "fail");
  BOOST_TEST(readOutcome(none.path, "finish=finished", 0, false, 1, {}).status == "finished");
  BOOST_TEST(readOutcome(none.path, "", -1, true, 1, {}).status == "timeout");
}

BOOST_AUTO_TEST_CASE(the_table_as_csv_and_summary) {
  ResultTable t({"NAV_X"}, 2);
  MatrixRow a;
  a.run.index = 2;
  a.run.rep = 1;
  a.run.args = {"--lockstep"};
  a.run.dir = "/o/run_002";
  a.mission = "s1_alpha";
  a.outcome.status = "fail";
  a.outcome.grade = "fail";
  a.outcome.exit_code = 1;
  a.outcome.wall_time = 5;
  a.outcome.report = {{"mhash", "X,Y"}};
  MatrixRow b = a;
  b.run.index = 1;
  b.outcome.status = "pass";
  b.outcome.sim_time = 524.2;
  b.outcome.vars["NAV_X"] = "3";
  t.add(a);
  t.add(b);
  const std::string csv = t.csv();
  BOOST_TEST(csv.substr(0, csv.find('\n')) ==
             "run,mission,args,rep,status,grade,finish,exit,sim_s,wall_s,report:mhash,"
             "MISSION_RESULT,MISSION_EVALUATED,NAV_X,dir");
  BOOST_TEST(
      csv.find("\n1,s1_alpha,--lockstep,1,pass,fail,,1,524.20,5.00,\"X,Y\",,,3,/o/run_002\n") !=
          std::string::npos,
      csv);
  const std::string s = t.summary(10);
  BOOST_TEST(s.find("2 runs: 1 pass, 0 finished ungraded, 1 fail, 0 timeout, 0 error") !=
                 std::string::npos,
             s);
  BOOST_TEST(s.find("12.00 missions per minute") != std::string::npos, s);
  BOOST_TEST(!t.allPassed());
}

BOOST_AUTO_TEST_CASE(the_progress_line) {
  MatrixProgress p{8, 4, 3, 1, 4, 62};
  BOOST_TEST(progressLine(p) == "[##########..........] 4/8  pass 3  fail 1  running 4  01:02");
}

// Stand-in missions of ours (their launch.sh names launch_mission.sh): each records when it
// ran, then says its grade as launch_mission.sh does.
BOOST_AUTO_TEST_CASE(the_runner_keeps_k_at_a_time_and_shows_failures_and_timeouts) {
  TempDir d;
  const std::string log = d.path + "/starts.log";
  write(d.path + "/good/launch.sh",
        "# launch_mission.sh stand-in\necho start >> " + log + "\nsleep 1\necho end >> " + log +
            "\necho \"dir=$PWD grade=pass finish=evaluated\"\n",
        true);
  write(d.path + "/bad/launch.sh",
        "# launch_mission.sh stand-in\necho \"grade=fail finish=evaluated\"\nexit 1\n", true);
  write(d.path + "/stuck/launch.sh", "# launch_mission.sh stand-in\nexec sleep 60\n", true);
  std::string error;
  std::vector<MatrixMission> missions;
  for (const char* m : {"good", "bad", "stuck"})
    missions.push_back(*inspectMission(d.path + "/" + m, error));
  MatrixOptions o;
  o.out = d.path + "/out";
  o.jobs = 2;
  o.runs = 2;
  o.timeout = 2;
  MatrixRunner runner(missions, o, "/nonexistent");
  int most_running = 0;
  runner.onProgress([&](const MatrixProgress& p, const MatrixRow*) {
    most_running = std::max(most_running, p.running);
  });
  std::atomic<bool> stop{false};
  const ResultTable t = runner.run(planRuns(missions, o), stop);
  BOOST_REQUIRE(t.rows().size() == 6u);
  BOOST_TEST(most_running == 2);
  BOOST_TEST(t.rows()[0].outcome.status == "pass");
  BOOST_TEST(t.rows()[1].outcome.status == "pass");
  BOOST_TEST(t.rows()[2].outcome.status == "fail");
  BOOST_TEST(t.rows()[2].outcome.exit_code == 1);
  BOOST_TEST(t.rows()[4].outcome.status == "timeout");
  BOOST_TEST(t.rows()[5].outcome.status == "timeout");
  BOOST_TEST(fs::exists(d.path + "/out/run_004/run.log"));
  // The two good runs overlapped: both started before either ended.
  BOOST_TEST(read(log).substr(0, 12) == "start\nstart\n");
}
