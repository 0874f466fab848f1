// pHelmIvP on the fixture missions of ../shared (NEEDS_SHARED).
#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "HelmRun.h"

using namespace helmtest;

// The guide's Bravo mission file as is: the helm drives from scripted NAV_* mail exactly as
// its modes say (survey toward the first point, then home on RETURN).
BOOST_AUTO_TEST_CASE(bravo_fixture_drives_from_scripted_nav_mail) {
  const char* shared = std::getenv("MOOSIVP_SHARED");
  std::ifstream in(std::string(shared ? shared : "../shared") +
                   "/fixtures/missions/s2_bravo/bravo.bhv");
  std::stringstream bravo;
  bravo << in.rdbuf();
  HelmRun run("", bravo.str());
  run.client->notify("NAV_X", 0.0);
  run.client->notify("NAV_Y", -10.0);
  run.client->notify("NAV_HEADING", 180.0);
  run.client->notify("MOOS_MANUAL_OVERRIDE", "false");
  BOOST_CHECK(run.waitFor("MODE", "INACTIVE"));
  run.mark();
  run.client->notify("DEPLOY", "true");
  BOOST_CHECK(run.waitFor("MODE", "ACTIVE:SURVEYING"));
  BOOST_CHECK(run.waitFor("DESIRED_SPEED", 2.0));
  // Toward (60,-40) from (0,-10): bearing 116.57, the nearest course point is 117.
  BOOST_CHECK(run.waitFor("DESIRED_HEADING", 117.0));
  run.mark();
  run.client->notify("RETURN", "true");
  BOOST_CHECK(run.waitFor("MODE", "ACTIVE:RETURNING"));
  // Home is (0,0), due north of (0,-10).
  BOOST_CHECK(run.waitFor("DESIRED_HEADING", 0.0));
}
