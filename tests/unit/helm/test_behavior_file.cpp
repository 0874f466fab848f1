#include <boost/test/unit_test.hpp>

#include "BehaviorFileReader.h"
#include "HelmTestSupport.h"

namespace {

BehaviorFile readText(const std::string& text) {
  BehaviorFile file;
  BehaviorFileReader(file).readText(text, "t.bhv");
  return file;
}

}  // namespace

BOOST_AUTO_TEST_CASE(guide_grammar_forms) {
  const auto f = readText(
      "INITIALIZE DEPLOY = false, RETURN = false\n"
      "initialize_ X = 5\n"
      "SET MODE = ACTIVE\n"
      "{\n"
      "  DEPLOY = true\n"
      "}\n"
      "behavior = BHV_Waypoint\n"
      "{\n"
      "  name = a   // comment\n"
      "  label = \"http://x\"\n"
      "}\n");
  BOOST_CHECK(f.ok());
  BOOST_REQUIRE_EQUAL(f.initializations.size(), 3u);
  BOOST_CHECK_EQUAL(f.initializations[0].var, "DEPLOY");
  BOOST_CHECK(!f.initializations[0].deferred);
  BOOST_CHECK(f.initializations[2].deferred);
  BOOST_CHECK_EQUAL(f.modes.size(), 1u);
  BOOST_REQUIRE_EQUAL(f.behaviors.size(), 1u);
  BOOST_CHECK_EQUAL(paramValue(f.behaviors[0], "label"), "\"http://x\"");
}

// A block whose `Behavior =` line is commented out, as the original's m2_berta ships one
// (`//Behavior = BHV_AvoidCollision`), is skipped with its parameters, as the original does.
BOOST_AUTO_TEST_CASE(a_block_without_its_behavior_line_is_skipped) {
  const auto f = readText(
      "Behavior = BHV_A\n{\n  name = a\n}\n"
      "//Behavior = BHV_AvoidCollision\n{\n  name = ac_\n  activeflag = X = 1\n}\n"
      "Behavior = BHV_B\n{\n  name = b\n}\n");
  BOOST_CHECK(f.ok());
  BOOST_REQUIRE_EQUAL(f.behaviors.size(), 2u);
  BOOST_CHECK_EQUAL(f.behaviors[1].type, "BHV_B");
  // Never closed, it is still a problem.
  BOOST_CHECK_EQUAL(readText("{\n  name = ac_\n").problems.size(), 1u);
}

BOOST_AUTO_TEST_CASE(problems_carry_file_and_line) {
  auto f = readText("Behavior = BHV_A\n{\n  name = a\n  this is not a pair\n}\n");
  BOOST_REQUIRE_EQUAL(f.problems.size(), 1u);
  BOOST_CHECK_EQUAL(f.problems[0].at.line, 4);
  BOOST_CHECK(f.problems[0].describe().rfind("t.bhv: Line 4: ", 0) == 0);

  f = readText("Behavior = BHV_A\n{\n  name = a\n");
  BOOST_REQUIRE_EQUAL(f.problems.size(), 1u);
  BOOST_CHECK_EQUAL(f.problems[0].at.line, 1);

  f = readText("Behavior = BHV_A\n  name = a\n}\n");
  BOOST_CHECK_GE(f.problems.size(), 1u);
  BOOST_CHECK_EQUAL(f.problems[0].at.line, 2);

  f = readText("foo bar\n}\ninitialize\nset MODE\n");
  BOOST_CHECK_EQUAL(f.problems.size(), 4u);

  BehaviorFile missing;
  BOOST_CHECK(!BehaviorFileReader(missing).readFile("/nonexistent/x.bhv"));
  BOOST_CHECK_EQUAL(missing.problems.size(), 1u);
}
