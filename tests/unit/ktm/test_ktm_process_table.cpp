#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>

#include "ProcessTable.h"

namespace fs = std::filesystem;

BOOST_AUTO_TEST_CASE(reads_this_test_itself_from_the_real_proc) {
  ProcessInfo me;
  BOOST_REQUIRE(readProcess("/proc", ::getpid(), me));
  BOOST_TEST(me.ppid == ::getppid());
  BOOST_TEST(me.uid == ::getuid());
  BOOST_TEST(me.cwd == fs::current_path().string());
  // The program this test runs in, as its command line names it.
  const auto& suite = boost::unit_test::framework::master_test_suite();
  BOOST_REQUIRE(suite.argc > 0);
  BOOST_TEST(fs::path(me.exe).filename() == fs::path(suite.argv[0]).filename());
  BOOST_REQUIRE(!me.argv.empty());
  bool found = false;
  for (const ProcessInfo& p : readProcessTable())
    if (p.pid == ::getpid()) found = true;
  BOOST_TEST(found);
}

BOOST_AUTO_TEST_CASE(reads_a_proc_tree_with_odd_names_and_rebuilt_programs) {
  const fs::path root = fs::temp_directory_path() / ("ktm_proc_" + std::to_string(::getpid()));
  fs::create_directories(root / "4242");
  fs::create_directories(root / "self");  // not a process
  std::ofstream(root / "4242/stat") << "4242 (odd) name) S 17 4242 4242 0 -1";
  std::ofstream(root / "4242/status") << "Name:\todd\nUid:\t1000\t1000\t1000\t1000\n";
  const char cmdline[] = "pHelmIvP\0targ_abe.moos\0pHelmIvP\0";
  std::ofstream(root / "4242/cmdline", std::ios::binary)
      << std::string(cmdline, sizeof(cmdline) - 1);
  fs::create_symlink("/tmp", root / "4242/cwd");
  fs::create_symlink("/opt/bin/pHelmIvP (deleted)", root / "4242/exe");
  const std::vector<ProcessInfo> table = readProcessTable(root.string());
  fs::remove_all(root);
  BOOST_REQUIRE(table.size() == 1u);
  const ProcessInfo& p = table[0];
  BOOST_TEST(p.pid == 4242);
  BOOST_TEST(p.ppid == 17);
  BOOST_TEST(p.state == 'S');
  BOOST_TEST(p.uid == 1000u);
  BOOST_TEST(p.cwd == "/tmp");
  BOOST_TEST(p.exe == "/opt/bin/pHelmIvP");
  BOOST_TEST(p.argv == std::vector<std::string>({"pHelmIvP", "targ_abe.moos", "pHelmIvP"}),
             boost::test_tools::per_element());
}
