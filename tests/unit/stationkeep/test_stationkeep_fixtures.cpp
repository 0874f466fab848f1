// BHV_StationKeep configured from the Charlie mission's own block (../shared): a clone
// without ../shared skips this executable.
#include <boost/test/unit_test.hpp>
#include <sstream>
#include <string>

#include "PluginHelm.h"

// The StationKeep block of the Charlie mission, as the fixture has it, under its mode.
BOOST_AUTO_TEST_CASE(charlie_block_center_activates_with_swing_time) {
  std::istringstream in(fixtureMissionFile("s3_charlie/charlie.bhv"));
  std::string line, block;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.find("BHV_StationKeep") != std::string::npos) inside = true;
    if (inside) block += line + "\n";
    if (inside && line.find('}') != std::string::npos) break;
  }
  BOOST_REQUIRE(block.find("swing_time = 10") != std::string::npos);
  PluginHelm h(block, courseSpeedDomain(), "charlie");
  BOOST_REQUIRE_MESSAGE(h.problems().empty(), h.problems().front());
  auto r = h.stepAt(100, 100);
  BOOST_CHECK(!r.decided);  // MODE is not STATION-KEEPING: idle
  h.mail("MODE", "STATION-KEEPING");
  r = h.stepAt(100, 100);
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_EQUAL(r.decision["speed"], 0);
  // Still coasting north during the 10 s swing: the point follows, no turn back.
  for (double y = 102; y <= 118; y += 2) {
    r = h.stepAt(100, y);
    BOOST_CHECK_EQUAL(r.decision["speed"], 0);
  }
  // Swing over (activated at t=2, now t=12): the point stays at (100,118). 8 m north of
  // it with inner 5, outer 10, outer_speed 1.0: 0.6 m/s back south.
  r = h.stepAt(100, 120);
  r = h.stepAt(100, 126);
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_EQUAL(r.decision["course"], 180);
  BOOST_CHECK_CLOSE(r.decision["speed"], 0.6, 1e-6);
  // Leaving the mode erases the circles; re-entering takes the present position again.
  h.mail("MODE", "LOITERING");
  r = h.stepAt(100, 126);
  BOOST_CHECK(lastPost(r, "VIEW_POLYGON", "_outer").find("active=false") != std::string::npos);
  h.mail("MODE", "STATION-KEEPING");
  r = h.stepAt(300, 300);
  BOOST_CHECK_EQUAL(r.decision["speed"], 0);
  BOOST_CHECK(isRingAround(lastPost(r, "VIEW_POLYGON", "_outer"), 300, 300, 10));
}
