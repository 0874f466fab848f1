#include <boost/test/unit_test.hpp>

#include "SkewEstimator.h"

BOOST_AUTO_TEST_CASE(first_sample_replaces_zero_then_smooths) {
  SkewEstimator e;
  e.reset(0, true);
  // Sent at 100, DB says 110.5, received at 101: measured = 110.5 - 100.5 = 10.
  BOOST_CHECK_CLOSE(e.addSample(100, 110.5, 101), 10.0, 1e-9);
  // Next measurement 20: 0.9 * 10 + 0.1 * 20 = 11.
  BOOST_CHECK_CLOSE(e.addSample(200, 220.5, 201), 11.0, 1e-9);
}

BOOST_AUTO_TEST_CASE(welcome_seeds_and_off_means_zero) {
  SkewEstimator e;
  e.reset(2.0, true);
  BOOST_CHECK_EQUAL(e.skew(), 2.0);
  BOOST_CHECK_CLOSE(e.addSample(0, 12, 0), 0.9 * 2 + 0.1 * 12, 1e-9);
  e.reset(5.0, false);
  BOOST_CHECK_EQUAL(e.skew(), 0);
  BOOST_CHECK_EQUAL(e.addSample(0, 100, 0), 0);
}

BOOST_AUTO_TEST_CASE(old_db_symmetric_assumption_decays_to_zero) {
  SkewEstimator e;
  e.reset(1.0, true);
  double rx = 50, tx = 60;
  double skew = e.addSample(tx + (tx - rx), tx, rx);  // measurement is exactly 0
  BOOST_CHECK_CLOSE(skew, 0.9, 1e-9);
}
