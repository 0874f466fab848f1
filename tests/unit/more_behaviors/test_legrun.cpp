#include <boost/test/unit_test.hpp>
#include <cmath>
#include <string>

#include "BehaviorTestHelm.h"
#include "LegPath.h"

BOOST_AUTO_TEST_CASE(keyhole_turn_geometry) {
  const auto pts = keyholeTurn(XYPoint(0, 0), XYPoint(100, 0), 20, true);
  BOOST_REQUIRE_EQUAL(pts.size(), 8u);
  for (const auto& p : pts) BOOST_CHECK_CLOSE(std::hypot(p.x() - 120, p.y()), 20, 1e-6);
  // Clockwise from the leg's end: first north of the centre's west, last the end itself.
  BOOST_CHECK_CLOSE(pts[0].x(), 120 - 20 / std::sqrt(2.0), 1e-6);
  BOOST_CHECK_CLOSE(pts[0].y(), 20 / std::sqrt(2.0), 1e-6);
  BOOST_CHECK_SMALL(std::hypot(pts[7].x() - 100, pts[7].y()), 1e-6);
  const auto port = keyholeTurn(XYPoint(0, 0), XYPoint(100, 0), 20, false);
  BOOST_CHECK_CLOSE(port[0].y(), -20 / std::sqrt(2.0), 1e-6);
  BOOST_CHECK(keyholeTurn(XYPoint(0, 0), XYPoint(100, 0), 0, true).empty());
  BOOST_CHECK_CLOSE(legFraction(XYPoint(0, 0), XYPoint(100, 0), 50, 7), 0.5, 1e-9);
  BOOST_CHECK_CLOSE(legFraction(XYPoint(0, 0), XYPoint(100, 0), 120, 0), 1.2, 1e-9);
}

namespace {
std::string legrun(const std::string& extra) {
  return "Behavior = BHV_LegRun\n{\n name = legrun\n condition = RUN = true\n"
         " p1 = 0,0\n p2 = 100,0\n speed = 2\n capture_radius = 5\n"
         " mid_flag = MID = $[LEGS]\n leg_flag = LEG_DONE = $[LEGS]\n endflag = LEGRUN = done\n" +
         extra + "}\n";
}
}  // namespace

// To p1 first, out to p2 with the mid-leg flag half way, back to p1; one lap (repeat 0)
// and it completes. An idle spell in between (the FixedTurn pause) keeps its place.
BOOST_AUTO_TEST_CASE(legrun_runs_the_leg_both_ways) {
  CleanHelm h(legrun(""));
  h.mail("RUN", "true");
  auto r = h.stepAt(-20, 0);
  BOOST_CHECK_CLOSE(r.decision.at("course"), 90, 1e-9);
  BOOST_CHECK_CLOSE(r.decision.at("speed"), 2, 1e-9);
  r = h.stepAt(-1, 0);  // p1 reached: the leg to p2
  BOOST_CHECK_CLOSE(r.decision.at("course"), 90, 1e-9);
  r = h.stepAt(51, 0);
  BOOST_CHECK_EQUAL(lastPost(r, "MID"), "0");
  h.mail("RUN", "false");
  r = h.stepAt(60, 10);
  BOOST_CHECK(!r.decided);
  h.mail("RUN", "true");
  r = h.stepAt(60, 10);                                   // resumed: still bound for p2
  BOOST_CHECK_CLOSE(r.decision.at("course"), 104, 1e-9);  // (60,10) -> (100,0)
  r = h.stepAt(97, 0);
  BOOST_CHECK_EQUAL(lastPost(r, "LEG_DONE"), "1");
  BOOST_CHECK_CLOSE(r.decision.at("course"), 270, 1e-9);
  r = h.stepAt(40, 0);
  BOOST_CHECK_EQUAL(lastPost(r, "MID"), "1");
  r = h.stepAt(3, 0);
  BOOST_CHECK_EQUAL(lastPost(r, "LEG_DONE"), "2");
  BOOST_CHECK_EQUAL(lastPost(r, "LEGRUN"), "done");
  BOOST_CHECK(!r.decided);
}

// With turn_rad the vehicle turns round a circle beyond the end before the next leg.
BOOST_AUTO_TEST_CASE(legrun_keyhole_turns) {
  CleanHelm h(legrun(" turn_rad = 20\n turn_dir = star\n repeat = 1\n"));
  h.mail("RUN", "true");
  h.stepAt(0, 0);
  auto r = h.stepAt(98, 0);  // p2 reached: toward the turn's first point, (105.9, 14.1)
  BOOST_CHECK_CLOSE(r.decision.at("course"), 29, 1e-9);
  PluginHelm bad("Behavior = BHV_LegRun\n{\n name = l\n p1 = 0,0\n}\n");
  BOOST_REQUIRE(bad.problems().empty());
  BOOST_CHECK_NE(lastPost(bad.stepAt(0, 0), "BHV_ERROR").find("p1 and p2"), std::string::npos);
}
