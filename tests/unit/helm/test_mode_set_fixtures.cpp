// Mode declarations of the fixture missions of ../shared (NEEDS_SHARED).
#include <boost/test/unit_test.hpp>
#include <cstdlib>

#include "BehaviorFileReader.h"
#include "HelmTestSupport.h"

namespace {

ModeSet modesOf(const std::string& fixture) {
  BehaviorFile file;
  const char* shared = std::getenv("MOOSIVP_SHARED");
  BehaviorFileReader(file).readFile(std::string(shared ? shared : "../shared") +
                                    "/fixtures/missions/" + fixture);
  return modesOfFile(file);
}

}  // namespace

BOOST_AUTO_TEST_CASE(bravo) {
  const auto modes = modesOf("s2_bravo/bravo.bhv");
  LogicValueMap v;
  v.set("DEPLOY", "false");
  v.set("RETURN", "false");
  BOOST_CHECK_EQUAL(modeOf(modes, v), "INACTIVE");
  v.set("DEPLOY", "true");
  BOOST_CHECK_EQUAL(modeOf(modes, v), "ACTIVE:SURVEYING");
  v.set("RETURN", "true");
  BOOST_CHECK_EQUAL(modeOf(modes, v), "ACTIVE:RETURNING");
  BOOST_CHECK_EQUAL(modes.getModeSetSpec(),
                    "---,ACTIVE#---,INACTIVE#ACTIVE,SURVEYING#ACTIVE,RETURNING");
  BOOST_CHECK((modes.getConditionVars() == std::vector<std::string>{"DEPLOY", "RETURN"}));
  BOOST_CHECK((modes.getModeVars() == std::vector<std::string>{"MODE"}));
}

BOOST_AUTO_TEST_CASE(charlie) {
  const auto modes = modesOf("s3_charlie/charlie.bhv");
  LogicValueMap v;
  v.set("DEPLOY", "true");
  v.set("LOITER", "true");
  v.set("RETURN", "false");
  v.set("STATION_KEEP", "false");
  BOOST_CHECK_EQUAL(modeOf(modes, v), "ACTIVE:LOITERING");
  v.set("STATION_KEEP", "true");
  BOOST_CHECK_EQUAL(modeOf(modes, v), "ACTIVE:STATION-KEEPING");
  v.set("STATION_KEEP", "false");
  v.set("RETURN", "true");
  BOOST_CHECK_EQUAL(modeOf(modes, v), "ACTIVE:RETURNING");
  v.set("DEPLOY", "false");
  BOOST_CHECK_EQUAL(modeOf(modes, v), "INACTIVE");
}

BOOST_AUTO_TEST_CASE(delta_internal_node_is_realisable) {
  const auto modes = modesOf("s4_delta/delta.bhv");
  LogicValueMap v;
  v.set("DEPLOY", "true");
  v.set("RETURN", "false");
  v.set("SURVEY", "false");
  BOOST_CHECK_EQUAL(modeOf(modes, v), "ACTIVE:LOITERING");
  v.set("RETURN", "true");
  BOOST_CHECK_EQUAL(modeOf(modes, v), "ACTIVE:RETURNING");
  v.set("RETURN", "false");
  v.set("SURVEY", "true");
  BOOST_CHECK_EQUAL(modeOf(modes, v), "ACTIVE:SURVEYING");
}

BOOST_AUTO_TEST_CASE(undefined_variables_leave_else_values) {
  const auto modes = modesOf("s2_bravo/bravo.bhv");
  BOOST_CHECK_EQUAL(modeOf(modes, LogicValueMap()), "INACTIVE");
}
