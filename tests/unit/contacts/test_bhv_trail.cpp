// BHV_Trail as a plugin (guide ch. 42): the trail point behind or beside the contact, cutting
// range to a point ahead of it from afar, shadowing within `radius`, PURSUIT and
// TRAIL_DISTANCE.
#include <boost/test/unit_test.hpp>

#include "ContactScenario.h"
#include "GeomUtils.h"

namespace {

std::string trail(const std::string& extra = "") {
  return "Behavior = BHV_Trail\n{\n name = trail\n pwt = 100\n contact = ben\n" + extra + "}\n";
}

}  // namespace

BOOST_AUTO_TEST_CASE(far_from_the_trail_point_it_cuts_range_to_a_point_ahead_of_it) {
  // The contact at (0,100) heading east: the trail point is 50 m behind it, (-50,100), and
  // ownship heads for the point nm_radius (20 m) ahead of that, at full speed.
  ContactScenario s(trail(), {0, 100, 90, 2});
  s.os = {-50, 0, 0, 2};
  HelmIterationResult r = s.step();
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_EQUAL(r.decision["course"], std::round(relAng(-50, 0, -30, 100)));
  BOOST_CHECK_CLOSE(r.decision["speed"], 4, 1e-6);
  BOOST_CHECK_EQUAL(lastPost(r, "PURSUIT"), "1");
  BOOST_CHECK_EQUAL(lastPost(r, "TRAIL_DISTANCE"), "100");
}

BOOST_AUTO_TEST_CASE(at_the_trail_point_it_shadows_and_the_angle_moves_it) {
  // trail_angle 90: a parallel track on the contact's starboard side, (0,50) here.
  ContactScenario s(trail(" trail_angle = 90\n"), {0, 100, 90, 2});
  s.os = {1, 51, 90, 2};
  HelmIterationResult r = s.step();
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_EQUAL(r.decision["course"], 90);
  BOOST_CHECK_CLOSE(r.decision["speed"], 2, 1e-6);
  BOOST_CHECK(lastPost(r, "VIEW_POINT").find("x=0,y=50") != std::string::npos);
  // Absolute: 180 is due south of the contact whatever its heading.
  ContactScenario a(trail(" trail_angle_type = absolute\n trail_range = 30\n"), {0, 100, 90, 2});
  a.os = {0, 69, 90, 2};
  BOOST_CHECK_EQUAL(lastPost(a.step(), "TRAIL_DISTANCE"), "1");
}
