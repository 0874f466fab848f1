// pHelmIvP's appcast body (HelmReport): the layout of the original's, in the states its
// sample does not show.
#include <boost/test/unit_test.hpp>

#include "HelmReport.h"

namespace {

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& line : lines) out += line + "\n";
  return out;
}

}  // namespace

// The parked helm before its first iteration, as the fixture logs' first appcasts show it.
BOOST_AUTO_TEST_CASE(parked_before_the_first_iteration) {
  HelmStatus s;
  s.domain.addDomain("speed", 0, 4, 41);
  BOOST_CHECK_EQUAL(joined(helmReportLines(s, false)),
                    "  Comms Policy: open\n"
                    "  Helm Iteration:  0\n"
                    "  IvP Functions:   0\n"
                    "  Pieces (Formed): 0\n"
                    "  Pieces (Cached): 0\n"
                    "  Mode(s):         \n"
                    "  SolveTime:   0.00   (max=0.00)\n"
                    "  CreateTime:  0.00   (max=0.00)\n"
                    "  LoopTime:    0.00   (max=0.00)\n"
                    "  Halted:         false   (0 warnings)\n"
                    "  Active Goal:    false\n"
                    "Helm Decision: []\n"
                    "Behaviors Spawnable: --------- (0)\n"
                    "Behaviors Active: ---------- (0)\n"
                    "Behaviors Running: --------- (0)\n"
                    "Behaviors Disabled: --------- (0)\n"
                    "Behaviors Idle: ------------ (0)\n"
                    "  \n"
                    "Behaviors Completed: ------- (0)\n"
                    "\n"
                    "Hold-On-Apps: none\n"
                    "\n"
                    "\n"
                    "Variable  Behavior  Time  Iter  Value\n"
                    "--------  --------  ----  ----  -----\n");
}

BOOST_AUTO_TEST_CASE(modes_running_completed_spawnable_and_hold_on_apps) {
  HelmStatus s;
  s.iteration = 12;
  s.time = 50;
  s.domain.addDomain("speed", 0, 4, 41);
  s.modes = {{"MODE", "ACTIVE:LOITERING"}};
  s.running = {BehaviorStatus{"bng-line", 43.5, 0, 100, 0, "0/0"}};
  s.completed = {BehaviorStatus{"avd_henry", 40, 0, 100, 0, "1/1"}};
  s.disabled = {BehaviorStatus{"bad", 45, 0, 100, 0, "n/a"}};
  s.spawnable = {"avd", "bng"};
  s.hold_on_apps = {"pBasicContactMgr", "pTaskManager"};
  const std::string text = joined(helmReportLines(s, false));
  BOOST_CHECK(text.find("  Mode(s):         ACTIVE:LOITERING\n") != std::string::npos);
  BOOST_CHECK(text.find("Helm Decision: [speed,0,4,41]\n") != std::string::npos);
  BOOST_CHECK(text.find("Behaviors Spawnable: --------- (2)\n  avd, bng\n") != std::string::npos);
  BOOST_CHECK(text.find("Behaviors Running: --------- (1)\n  bng-line [6.50] (upd=0/0)\n") !=
              std::string::npos);
  BOOST_CHECK(text.find("Behaviors Disabled: --------- (1)\n  bad[5.00]\n") != std::string::npos);
  BOOST_CHECK(text.find("Behaviors Completed: ------- (1)\n  avd_henry[10.00]\n\n") !=
              std::string::npos);
  BOOST_CHECK(text.find("Hold-On-Apps: pBasicContactMgr, pTaskManager\n") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(posts_table_columns_fit_their_longest_cell) {
  HelmStatus s;
  s.posts["WPT_INDEX"] = BehaviorPost{"waypt_return", 405.24, 1467, "0"};
  s.posts["VIEW_SEGLIST"] = BehaviorPost{"w", 5, 3, std::string(56, 'v')};
  const auto lines = helmReportLines(s, false);
  const std::vector<std::string> table(lines.end() - 4, lines.end());
  BOOST_CHECK_EQUAL(table[0], "Variable      Behavior      Time    Iter  Value");
  BOOST_CHECK_EQUAL(table[1], "------------  ------------  ------  ----  " + std::string(55, '-'));
  BOOST_CHECK_EQUAL(table[2], "VIEW_SEGLIST  w             5.00    3     " + std::string(27, 'v') +
                                  ".." + std::string(26, 'v'));
  BOOST_CHECK_EQUAL(table[3], "WPT_INDEX     waypt_return  405.24  1467  0");
}

// Guide §7.2.2: a helm in MALCONFIG says so in a banner under its configuration warnings.
BOOST_AUTO_TEST_CASE(malconfig_banner) {
  const auto lines = helmReportLines(HelmStatus{}, true);
  BOOST_REQUIRE_EQUAL(lines.size(), 6u);
  BOOST_CHECK_EQUAL(lines[2], "!!  The helm is in the MALCONFIG state due to  !!");
  BOOST_CHECK_EQUAL(lines[3], "!!  unresolved configuration warnings.         !!");
  for (const auto& line : lines) BOOST_CHECK_EQUAL(line.size(), lines[0].size());
}
