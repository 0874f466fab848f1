#include <boost/test/unit_test.hpp>

#include "LinearFit.h"

BOOST_AUTO_TEST_CASE(exact_plane) {
  std::vector<double> pts = {0, 0, 4, 0, 0, 4, 4, 4, 2, 2};
  std::vector<double> vals;
  for (int i = 0; i < 5; ++i) vals.push_back(3 * pts[2 * i] - 2 * pts[2 * i + 1] + 7);
  std::vector<double> c;
  BOOST_REQUIRE(fitLinear(2, pts, vals, c));
  BOOST_CHECK_CLOSE(c[0], 3, 1e-9);
  BOOST_CHECK_CLOSE(c[1], -2, 1e-9);
  BOOST_CHECK_CLOSE(c[2], 7, 1e-9);
}

BOOST_AUTO_TEST_CASE(thin_and_degenerate) {
  // All samples share y: its coefficient is zero, x still fits.
  std::vector<double> pts = {0, 5, 2, 5, 4, 5};
  std::vector<double> vals = {1, 2, 3};
  std::vector<double> c;
  BOOST_REQUIRE(fitLinear(2, pts, vals, c));
  BOOST_CHECK_CLOSE(c[0], 0.5, 1e-9);
  BOOST_CHECK_EQUAL(c[1], 0);
  BOOST_CHECK_CLOSE(c[2], 1, 1e-9);
  // One point: a constant.
  BOOST_REQUIRE(fitLinear(2, {3, 3}, {9}, c));
  BOOST_CHECK_CLOSE(c[2], 9, 1e-9);
  BOOST_CHECK(!fitLinear(2, {}, {}, c));
  BOOST_CHECK(!fitLinear(2, {1}, {1}, c));
}

BOOST_AUTO_TEST_CASE(least_squares) {
  // y = x^2 at 0,1,2: the best line is 2x - 1/3.
  std::vector<double> c;
  BOOST_REQUIRE(fitLinear(1, {0, 1, 2}, {0, 1, 4}, c));
  BOOST_CHECK_CLOSE(c[0], 2, 1e-9);
  BOOST_CHECK_CLOSE(c[1], -1.0 / 3, 1e-9);
}
