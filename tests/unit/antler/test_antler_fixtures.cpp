// The Antler block of the real Alpha mission file (../shared/fixtures), tabs and all.
#include <boost/test/unit_test.hpp>
#include <cstdlib>

#include "AntlerConfig.h"

BOOST_AUTO_TEST_CASE(real_fixture_mission) {
  std::string error;
  const char* shared = std::getenv("MOOSIVP_SHARED");
  BOOST_REQUIRE(shared);
  auto m = MissionFile::load(std::string(shared) + "/fixtures/missions/s1_alpha/alpha.moos", error);
  BOOST_REQUIRE_MESSAGE(m, error);
  std::optional<AntlerConfig> c = AntlerConfig::fromMission(*m);
  BOOST_REQUIRE(c);
  BOOST_CHECK(c->problems.empty());
  BOOST_CHECK_EQUAL(c->ms_between_launches, 200);
  BOOST_REQUIRE_EQUAL(c->launches.size(), 9u);
  BOOST_CHECK_EQUAL(c->launches.front().run.program, "MOOSDB");
  BOOST_CHECK_EQUAL(c->launches[5].run.program, "pMarineViewer");  // tab-separated in the file
  BOOST_CHECK_EQUAL(c->launches.back().run.program, "pRealm");
}
