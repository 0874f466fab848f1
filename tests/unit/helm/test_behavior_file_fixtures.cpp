// The .bhv reader on the fixture missions of ../shared (NEEDS_SHARED).
#include <boost/test/unit_test.hpp>
#include <cstdlib>

#include "BehaviorFileReader.h"
#include "HelmTestSupport.h"

namespace {

std::string fixture(const std::string& rel) {
  const char* shared = std::getenv("MOOSIVP_SHARED");
  return std::string(shared ? shared : "../shared") + "/fixtures/missions/" + rel;
}

BehaviorFile readFixture(const std::string& rel) {
  BehaviorFile file;
  BehaviorFileReader reader(file);
  BOOST_REQUIRE(reader.readFile(fixture(rel)));
  for (const auto& p : file.problems) BOOST_TEST_MESSAGE(p.describe());
  return file;
}

}  // namespace

BOOST_AUTO_TEST_CASE(alpha_fixture) {
  const auto f = readFixture("s1_alpha/alpha.bhv");
  BOOST_CHECK(f.ok());
  BOOST_REQUIRE_EQUAL(f.behaviors.size(), 3u);
  BOOST_CHECK_EQUAL(f.behaviors[0].type, "BHV_Waypoint");
  BOOST_CHECK_EQUAL(paramValue(f.behaviors[0], "name"), "waypt_survey");
  BOOST_CHECK_EQUAL(paramValue(f.behaviors[2], "duration_reset"), "CONST_SPD_RESET=true");
  // A "$(PX)" macro in a value is the behavior's business, kept verbatim.
  BOOST_CHECK_EQUAL(paramValue(f.behaviors[0], "wptflag"), "PREV=$(PX),$(PY)");
  BOOST_CHECK(f.modes.empty());
  BOOST_CHECK_EQUAL(f.initializations.size(), 2u);
}

BOOST_AUTO_TEST_CASE(bravo_fixture_modes) {
  const auto f = readFixture("s2_bravo/bravo.bhv");
  BOOST_CHECK(f.ok());
  BOOST_REQUIRE_EQUAL(f.modes.size(), 2u);
  BOOST_CHECK_EQUAL(f.modes[0].var, "MODE");
  BOOST_CHECK_EQUAL(f.modes[0].value, "ACTIVE");
  BOOST_CHECK_EQUAL(f.modes[0].parent, "");
  BOOST_CHECK_EQUAL(f.modes[0].else_value, "INACTIVE");
  BOOST_REQUIRE_EQUAL(f.modes[0].conditions.size(), 1u);
  BOOST_CHECK_EQUAL(f.modes[0].conditions[0].text, "DEPLOY = true");
  BOOST_CHECK_EQUAL(f.modes[1].parent, "ACTIVE");
  BOOST_CHECK_EQUAL(f.modes[1].else_value, "RETURNING");
  BOOST_CHECK_EQUAL(f.modes[1].conditions[0].text, "RETURN != true");
  BOOST_CHECK_EQUAL(f.modes[1].at.line, 14);
  BOOST_REQUIRE_EQUAL(f.behaviors.size(), 3u);
  // "Behavior=BHV_ConstantHeading" without blanks, and a tab-indented condition.
  BOOST_CHECK_EQUAL(f.behaviors[2].type, "BHV_ConstantHeading");
  BOOST_CHECK_EQUAL(paramValue(f.behaviors[2], "condition"), "MODE==TURNING");
  BOOST_CHECK_EQUAL(paramValue(f.behaviors[2], "endflag", 2), "TURN  = finish");
  // A trailing comment is not part of the value.
  BOOST_CHECK_EQUAL(paramValue(f.behaviors[0], "speed"), "2.0");
}

BOOST_AUTO_TEST_CASE(charlie_and_delta_fixtures) {
  const auto c = readFixture("s3_charlie/charlie.bhv");
  BOOST_CHECK(c.ok());
  BOOST_REQUIRE_EQUAL(c.initializations.size(), 4u);
  BOOST_CHECK_EQUAL(c.initializations[1].var, "RETURN");
  BOOST_CHECK_EQUAL(c.initializations[1].value, "false");
  BOOST_REQUIRE_EQUAL(c.modes.size(), 3u);
  BOOST_CHECK_EQUAL(c.modes[1].conditions[0].text, "(LOITER = true) and (RETURN != true)");
  BOOST_CHECK_EQUAL(c.modes[2].else_value, "STATION-KEEPING");
  const auto d = readFixture("s4_delta/delta.bhv");
  BOOST_CHECK(d.ok());
  BOOST_CHECK_EQUAL(d.behaviors.size(), 6u);
  BOOST_CHECK_EQUAL(d.modes.size(), 3u);
  BOOST_CHECK_EQUAL(d.modes[0].value, "ACTIVE");  // "Set MODE" capitalised
  BOOST_CHECK_EQUAL(d.modes[1].else_value, "");   // "} " with nothing after it
}
