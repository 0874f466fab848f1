#include <boost/test/unit_test.hpp>
#include <cmath>

#include "ScalarPID.h"

namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(proportional_derivative_integral) {
  ScalarPID pid;
  pid.setGains({0.9, 0.3, 0.3, 0.07, 100});  // alpha.moos yaw gains
  // First run: no dt, so P only.
  BOOST_TEST(pid.run(10, 0) == 9.0, tt::tolerance(1e-9));
  // error 8 over 0.05 s: P 7.2, D 0.3*(8-10)/0.05 = -12, I capped at 0.07.
  BOOST_TEST(pid.run(8, 0.05) == 7.2 - 12 + 0.07, tt::tolerance(1e-9));
  BOOST_TEST(pid.integral() == 0.07 / 0.3, tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(output_and_windup_limits) {
  ScalarPID pid;
  pid.setGains({1, 1, 0, 5, 20});
  BOOST_TEST(pid.run(100, 0) == 20.0);
  for (int i = 0; i < 100; ++i) pid.run(1, 1);
  BOOST_TEST(pid.integral() == 5.0);
  BOOST_TEST(pid.run(-1, 1) == -1 + 4.0, tt::tolerance(1e-9));
  pid.reset();
  BOOST_TEST(pid.integral() == 0.0);
  BOOST_TEST(pid.run(NAN, 1) == 0.0);
}

BOOST_AUTO_TEST_CASE(zero_ki_keeps_no_integral) {
  ScalarPID pid;
  pid.setGains({1, 0, 0, 0.07, 100});
  pid.run(3, 1);
  pid.run(3, 1);
  BOOST_TEST(pid.integral() == 0.0);
}
