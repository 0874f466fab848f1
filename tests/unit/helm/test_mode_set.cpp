#include <boost/test/unit_test.hpp>
#include <cstdlib>

#include "BehaviorFileReader.h"
#include "ModeSet.h"

namespace {

ModeSet modesOf(const std::string& text_or_fixture, bool fixture = false) {
  BehaviorFile file;
  BehaviorFileReader reader(file);
  if (fixture) {
    const char* shared = std::getenv("MOOSIVP_SHARED");
    reader.readFile(std::string(shared ? shared : "../shared") + "/fixtures/missions/" +
                    text_or_fixture);
  } else {
    reader.readText(text_or_fixture, "t.bhv");
  }
  BOOST_REQUIRE(file.ok());
  ModeSet modes;
  std::vector<FileProblem> problems;
  modes.build(file.modes, problems);
  BOOST_REQUIRE(problems.empty());
  return modes;
}

std::string mode(const ModeSet& modes, LogicValueMap vars) { return modes.evaluate(vars)["MODE"]; }

}  // namespace

BOOST_AUTO_TEST_CASE(bravo) {
  const auto modes = modesOf("s2_bravo/bravo.bhv", true);
  LogicValueMap v;
  v.set("DEPLOY", "false");
  v.set("RETURN", "false");
  BOOST_CHECK_EQUAL(mode(modes, v), "INACTIVE");
  v.set("DEPLOY", "true");
  BOOST_CHECK_EQUAL(mode(modes, v), "ACTIVE:SURVEYING");
  v.set("RETURN", "true");
  BOOST_CHECK_EQUAL(mode(modes, v), "ACTIVE:RETURNING");
  BOOST_CHECK_EQUAL(modes.getModeSetSpec(),
                    "---,ACTIVE#---,INACTIVE#ACTIVE,SURVEYING#ACTIVE,RETURNING");
  BOOST_CHECK((modes.getConditionVars() == std::vector<std::string>{"DEPLOY", "RETURN"}));
  BOOST_CHECK((modes.getModeVars() == std::vector<std::string>{"MODE"}));
}

BOOST_AUTO_TEST_CASE(charlie) {
  const auto modes = modesOf("s3_charlie/charlie.bhv", true);
  LogicValueMap v;
  v.set("DEPLOY", "true");
  v.set("LOITER", "true");
  v.set("RETURN", "false");
  v.set("STATION_KEEP", "false");
  BOOST_CHECK_EQUAL(mode(modes, v), "ACTIVE:LOITERING");
  v.set("STATION_KEEP", "true");
  BOOST_CHECK_EQUAL(mode(modes, v), "ACTIVE:STATION-KEEPING");
  v.set("STATION_KEEP", "false");
  v.set("RETURN", "true");
  BOOST_CHECK_EQUAL(mode(modes, v), "ACTIVE:RETURNING");
  v.set("DEPLOY", "false");
  BOOST_CHECK_EQUAL(mode(modes, v), "INACTIVE");
}

BOOST_AUTO_TEST_CASE(delta_internal_node_is_realisable) {
  const auto modes = modesOf("s4_delta/delta.bhv", true);
  LogicValueMap v;
  v.set("DEPLOY", "true");
  v.set("RETURN", "false");
  v.set("SURVEY", "false");
  BOOST_CHECK_EQUAL(mode(modes, v), "ACTIVE:LOITERING");
  v.set("RETURN", "true");
  BOOST_CHECK_EQUAL(mode(modes, v), "ACTIVE:RETURNING");
  v.set("RETURN", "false");
  v.set("SURVEY", "true");
  BOOST_CHECK_EQUAL(mode(modes, v), "ACTIVE:SURVEYING");
}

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
  BOOST_CHECK_EQUAL(mode(modes, v), "Alpha:Echo");
  v.set("WATER_DEPTH", "Deep");
  BOOST_CHECK_EQUAL(mode(modes, v), "Alpha:Echo:Sierra");
  v.set("SITE", "Archipelagos");
  BOOST_CHECK_EQUAL(mode(modes, v), "Alpha:Bravo");
  v.set("MISSION", "LOITERING");
  BOOST_CHECK_EQUAL(mode(modes, v), "Charlie:Foxtrot");
  v.set("MISSION", "TRANSIT");
  BOOST_CHECK_EQUAL(mode(modes, v), "Charlie:Delta");
}

BOOST_AUTO_TEST_CASE(undefined_variables_leave_else_values) {
  const auto modes = modesOf("s2_bravo/bravo.bhv", true);
  BOOST_CHECK_EQUAL(mode(modes, LogicValueMap()), "INACTIVE");
}

BOOST_AUTO_TEST_CASE(bad_condition_reported_with_line_and_column) {
  BehaviorFile file;
  BehaviorFileReader(file).readText("set MODE = A {\n  (X = 1) and Y = 2\n}\n", "m.bhv");
  ModeSet modes;
  std::vector<FileProblem> problems;
  modes.build(file.modes, problems);
  BOOST_REQUIRE_EQUAL(problems.size(), 1u);
  BOOST_CHECK(problems[0].describe().find("m.bhv:2: ") == 0);
  BOOST_CHECK(problems[0].describe().find("column 13") != std::string::npos);
}
