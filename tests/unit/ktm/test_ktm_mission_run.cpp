#include <boost/test/unit_test.hpp>

#include "MissionRun.h"

namespace {

ProcessInfo proc(pid_t pid, pid_t ppid, const std::string& cwd, const std::string& exe,
                 std::vector<std::string> argv, uid_t uid = 1000, char state = 'S') {
  return {pid, ppid, uid, state, cwd, exe, std::move(argv)};
}

// Two runs of the same user (folders A and B), another user's run in A, and bystanders.
std::vector<ProcessInfo> table() {
  return {
      proc(1, 0, "/", "/sbin/init", {"init"}),
      proc(100, 1, "/home/u/A", "/bin/bash", {"bash", "./launch.sh", "10"}),
      proc(110, 100, "/home/u/A", "/opt/moos/bin/pAntler", {"pAntler", "targ_abe.moos"}),
      proc(111, 110, "/home/u/A", "/opt/moos/bin/MOOSDB", {"MOOSDB", "targ_abe.moos", "MOOSDB"}),
      proc(112, 110, "/home/u/A", "/opt/moos/bin/pHelmIvP",
           {"pHelmIvP", "targ_abe.moos", "pHelmIvP"}),
      proc(113, 110, "/home/u/A", "/usr/bin/pMyOwnApp", {"pMyOwnApp", "targ_abe.moos", "pMine"}),
      proc(120, 100, "/home/u/A", "/opt/moos/bin/uMAC", {"uMAC", "--paused", "targ_shore.moos"}),
      // Its pAntler died: reparented to init, still a MOOS program on a mission file.
      proc(130, 1, "/home/u/A", "/opt/moos/bin/pShare", {"pShare", "targ_ben.moos", "pShare"}),
      // The mission runs it, though it is not installed beside ktm.
      proc(131, 1, "/home/u/A", "/usr/local/bin/iM300", {"iM300", "targ_ben.moos", "iM300"}),
      proc(140, 100, "/home/u/A", "/usr/bin/vim", {"vim", "targ_abe.moos"}),
      proc(141, 110, "/home/u/A", "/opt/moos/bin/uSimMarineV22", {"uSimMarineV22"}, 1000, 'Z'),
      proc(200, 1, "/home/u/B", "/opt/moos/bin/pAntler", {"pAntler", "b.moos"}),
      proc(201, 200, "/home/u/B", "/opt/moos/bin/MOOSDB", {"MOOSDB", "b.moos", "MOOSDB"}),
      proc(300, 1, "/home/u/A", "/opt/moos/bin/pAntler", {"pAntler", "targ_abe.moos"}, 1001),
      proc(301, 300, "/home/u/A", "/opt/moos/bin/MOOSDB", {"MOOSDB", "targ_abe.moos"}, 1001),
  };
}

RunScope scopeA() {
  RunScope s;
  s.folder = "/home/u/A";
  s.uid = 1000;
  s.moos_programs = {"pAntler", "MOOSDB", "pHelmIvP", "uMAC", "pShare", "uSimMarineV22"};
  s.mission_programs = [](const std::string& mission) {
    return mission == "targ_ben.moos" ? std::set<std::string>{"iM300", "pShare"}
                                      : std::set<std::string>{};
  };
  return s;
}

std::vector<pid_t> pids(const std::vector<ProcessInfo>& ps) {
  std::vector<pid_t> out;
  for (const ProcessInfo& p : ps) out.push_back(p.pid);
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_runs_of_a_folder_are_its_antlers_their_apps_and_stray_moos_programs) {
  BOOST_TEST(pids(processesOfRuns(table(), scopeA())) ==
                 std::vector<pid_t>({110, 111, 112, 113, 120, 130, 131}),
             boost::test_tools::per_element());
  // Not the script, not the editor, not the zombie, not run B, not the other user's run.
}

BOOST_AUTO_TEST_CASE(another_folder_is_another_run) {
  RunScope b = scopeA();
  b.folder = "/home/u/B";
  BOOST_TEST(pids(processesOfRuns(table(), b)) == std::vector<pid_t>({200, 201}),
             boost::test_tools::per_element());
  b.folder = "/home/u";
  BOOST_TEST(processesOfRuns(table(), b).empty());  // not the folders below either
}

BOOST_AUTO_TEST_CASE(names_pick_programs_or_moos_names_among_them) {
  RunScope s = scopeA();
  s.names = {"pHelmIvP", "pMine", "uMAC", "vim"};
  BOOST_TEST(pids(processesOfRuns(table(), s)) == std::vector<pid_t>({112, 113, 120}),
             boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(the_program_name_comes_from_its_file_else_argv0) {
  BOOST_TEST(programName(proc(1, 0, "/", "/a/b/pHelmIvP", {"x"})) == "pHelmIvP");
  BOOST_TEST(programName(proc(1, 0, "/", "", {"/c/d/uMAC", "m.moos"})) == "uMAC");
  BOOST_TEST(programName(proc(1, 0, "/", "", {})) == "");
}
