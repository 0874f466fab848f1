// The CPA of candidate maneuvers (guide 38.6, Fig. 105): ranges at the closest point of
// approach for ownship legs against a contact holding its course and speed.
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "CPAEngine.h"

BOOST_AUTO_TEST_CASE(head_on_course_is_a_collision_and_turning_away_opens_the_cpa) {
  const MotionState os{0, 0, 0, 2};
  const MotionState cn{0, 200, 180, 2};
  const CPAEngine cpa(os, cn);
  BOOST_CHECK_CLOSE(cpa.range(), 200, 1e-9);
  BOOST_CHECK_SMALL(cpa.evalCPA(0, 2, 60), 1e-9);  // straight at it: meets after 50 s
  BOOST_CHECK_CLOSE(cpa.evalTimeCPA(0, 2, 60), 50, 1e-9);
  // With a 20 s leg the vehicles are still 120 m apart at its end.
  BOOST_CHECK_CLOSE(cpa.evalCPA(0, 2, 20), 120, 1e-9);
  // Heading east at 2 m/s: the relative motion is (-2,-2); closest at t=50, range 100*sqrt2.
  BOOST_CHECK_CLOSE(cpa.evalCPA(90, 2, -1), 100 * std::sqrt(2.0), 1e-9);
  // Opening legs have their closest point now.
  BOOST_CHECK_CLOSE(cpa.evalCPA(180, 3, 60), 200, 1e-9);
  BOOST_CHECK_EQUAL(cpa.evalTimeCPA(180, 3, 60), 0);
  BOOST_CHECK_SMALL(cpa.cpaOnPresentLeg(60), 1e-9);
}

BOOST_AUTO_TEST_CASE(stopping_leaves_the_contact_to_pass_at_its_own_offset) {
  const MotionState os{0, 0, 0, 0};
  const MotionState cn{30, 100, 180, 2};  // will pass 30 m to the east
  const CPAEngine cpa(os, cn);
  BOOST_CHECK_CLOSE(cpa.evalCPA(123, 0, -1), 30, 1e-9);
  BOOST_CHECK_CLOSE(cpa.evalTimeCPA(0, 0, -1), 50, 1e-9);
}

BOOST_AUTO_TEST_CASE(bow_and_stern_crossings) {
  // The contact heads east from (0,100) at 2 m/s; ownship starts at the origin.
  const MotionState os{0, 0, 0, 2};
  const MotionState cn{0, 100, 90, 2};
  const CPAEngine cpa(os, cn);
  double ahead = 0;
  // North-north-east at 5 m/s: ownship reaches the contact's track 11.5 m ahead of it.
  BOOST_CHECK(cpa.crossesBow(30, 5, 120, ahead));
  BOOST_CHECK_CLOSE(ahead, 100 / (5 * std::cos(M_PI / 6)) * 0.5, 1e-6);
  BOOST_CHECK(!cpa.crossesStern(30, 5, 120));
  // At 4 m/s its eastward speed is the contact's: straight into it, neither ahead nor astern.
  BOOST_CHECK_SMALL(cpa.evalCPA(30, 4, 120), 1e-9);
  // North-west: behind the contact's stern.
  BOOST_CHECK(!cpa.crossesBow(315, 2, 120, ahead));
  BOOST_CHECK(cpa.crossesStern(315, 2, 120));
  // Too short a leg to reach the track.
  BOOST_CHECK(!cpa.crossesBow(30, 5, 5, ahead));
  // Parallel to the contact never crosses.
  BOOST_CHECK(!cpa.crossesBow(90, 2, 120, ahead));
}

BOOST_AUTO_TEST_CASE(where_the_contact_passes_across_the_candidate_heading) {
  // Head-on, the contact 10 m to the east of ownship's track: on a northward leg it passes
  // 10 m to starboard; turning east of it a little puts it to port.
  const MotionState os{0, 0, 0, 2};
  const MotionState cn{10, 200, 180, 2};
  const CPAEngine cpa(os, cn);
  auto lateral = [&](double h, double v) {
    const double r = h * M_PI / 180;
    return cpa.lateralAtCPA(std::sin(r), std::cos(r), std::sin(r) * v, std::cos(r) * v, -1);
  };
  BOOST_CHECK_CLOSE(lateral(0, 2), 10, 1e-6);
  BOOST_CHECK_LT(lateral(20, 2), 0);
  BOOST_CHECK_GT(lateral(340, 2), 10);
  double a1 = 0, a2 = 0;
  BOOST_CHECK_EQUAL(
      cpa.crossesBow(20, 2, 60, a1),
      cpa.crossesBowByVelocity(std::sin(M_PI / 9) * 2, std::cos(M_PI / 9) * 2, 60, a2));
  BOOST_CHECK_CLOSE(a1, a2, 1e-9);
}
