#include <boost/test/unit_test.hpp>

#include "BehaviorFileReader.h"
#include "HelmTestSupport.h"

namespace {

ModeSet modesOf(const std::string& text) {
  BehaviorFile file;
  BehaviorFileReader(file).readText(text, "t.bhv");
  return modesOfFile(file);
}

}  // namespace

// Guide Figure 15: a three-level hierarchy; a grandchild's parent line spells the path.
BOOST_AUTO_TEST_CASE(figure15_fictional_hierarchy) {
  const auto modes = modesOf(
      "set MODE = Alpha {\n MISSION = SURVEYING\n} Charlie\n"
      "set MODE = Echo {\n MODE = Alpha\n SITE != Archipelagos\n} Bravo\n"
      "set MODE = Sierra {\n MODE = Alpha:Echo\n WATER_DEPTH = Deep\n}\n"
      "set MODE = Echo_wrong {\n MODE = Echo\n WATER_DEPTH = Medium\n}\n"
      "set MODE = Foxtrot {\n MODE = Charlie\n MISSION = LOITERING\n} Delta\n");
  LogicValueMap v;
  v.set("MISSION", "SURVEYING");
  v.set("SITE", "Bermuda");
  v.set("WATER_DEPTH", "Medium");
  BOOST_CHECK_EQUAL(modeOf(modes, v), "Alpha:Echo");
  v.set("WATER_DEPTH", "Deep");
  BOOST_CHECK_EQUAL(modeOf(modes, v), "Alpha:Echo:Sierra");
  v.set("SITE", "Archipelagos");
  BOOST_CHECK_EQUAL(modeOf(modes, v), "Alpha:Bravo");
  v.set("MISSION", "LOITERING");
  BOOST_CHECK_EQUAL(modeOf(modes, v), "Charlie:Foxtrot");
  v.set("MISSION", "TRANSIT");
  BOOST_CHECK_EQUAL(modeOf(modes, v), "Charlie:Delta");
}

BOOST_AUTO_TEST_CASE(bad_condition_reported_with_line_and_column) {
  BehaviorFile file;
  BehaviorFileReader(file).readText("set MODE = A {\n  (X = 1) and Y = 2\n}\n", "m.bhv");
  ModeSet modes;
  std::vector<FileProblem> problems;
  modes.build(file.modes, problems);
  BOOST_REQUIRE_EQUAL(problems.size(), 1u);
  BOOST_CHECK(problems[0].describe().find("m.bhv: Line 2: ") == 0);
  BOOST_CHECK(problems[0].describe().find("column 13") != std::string::npos);
}
