#include <boost/test/unit_test.hpp>
#include <cmath>

#include "AngleUtils.h"

BOOST_AUTO_TEST_CASE(wrapping) {
  BOOST_TEST(angle360(-90) == 270.0);
  BOOST_TEST(angle360(720) == 0.0);
  BOOST_TEST(angle360(359.5) == 359.5);
  BOOST_TEST(angle180(270) == -90.0);
  BOOST_TEST(angle180(180) == 180.0);
  BOOST_TEST(angle360(NAN) == 0.0);
}

BOOST_AUTO_TEST_CASE(rel_ang_is_compass_bearing) {
  BOOST_TEST(relAng(0, 0, 0, 10) == 0.0);
  BOOST_TEST(relAng(0, 0, 10, 0) == 90.0);
  BOOST_TEST(relAng(0, 0, 0, -10) == 180.0);
  BOOST_TEST(relAng(0, 0, -10, 0) == 270.0);
  BOOST_TEST(relAng(5, 5, 10, 10) == 45.0, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(heading_and_yaw) {
  // pNodeReporter's example: HDG=190.45 goes with YAW=-1.753119 (guide 52).
  BOOST_TEST(headingToRadians(190.45) == -1.753119, boost::test_tools::tolerance(1e-4));
  BOOST_TEST(radToHeading(-1.753119) == 190.45, boost::test_tools::tolerance(1e-4));
  BOOST_TEST(headingToRadians(90) == 0.0);
}

BOOST_AUTO_TEST_CASE(differences) {
  BOOST_TEST(angleDiff(350, 10) == 20.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(headingDelta(350, 10) == 20.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(headingDelta(10, 350) == -20.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(aspectDiff(0, 170) == 10.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(containsAngle(350, 20, 5));
  BOOST_TEST(!containsAngle(350, 20, 180));
  BOOST_TEST(speedInHeading(0, 2, 60) == 1.0, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(heading_average_wraps) {
  // Guide 54: the average of 359 and 1 is 0, not 180.
  const double a = headingAverage(359, 1);
  BOOST_TEST((a < 1e-9 || a > 360 - 1e-9));
  BOOST_TEST(headingAverage(80, 100) == 90.0, boost::test_tools::tolerance(1e-9));
}
