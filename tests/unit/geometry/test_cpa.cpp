#include <boost/test/unit_test.hpp>

#include "CPA.h"

namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(head_on_meets) {
  // Ownship north at 2 m/s from origin, contact south at 2 m/s from (0,100): meet at t=25.
  CPAResult r = computeCPA(0, 0, 0, 2, 0, 100, 180, 2);
  BOOST_TEST(r.range == 0.0, tt::tolerance(1e-9));
  BOOST_TEST(r.time == 25.0, tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(crossing_offset) {
  // Contact 100 m east moving west on y=50; ownship stationary: closest 50 m at t=50.
  CPAResult r = computeCPA(0, 0, 0, 0, 100, 50, 270, 2);
  BOOST_TEST(r.range == 50.0, tt::tolerance(1e-9));
  BOOST_TEST(r.time == 50.0, tt::tolerance(1e-9));
  CPAResult capped = computeCPA(0, 0, 0, 0, 100, 50, 270, 2, 10);
  BOOST_TEST(capped.time == 10.0);
  BOOST_TEST(capped.range == 94.339811, tt::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(opening_is_now) {
  CPAResult r = computeCPAToPoint(0, 0, 180, 1, 0, 10);
  BOOST_TEST(r.time == 0.0);
  BOOST_TEST(r.range == 10.0);
}
