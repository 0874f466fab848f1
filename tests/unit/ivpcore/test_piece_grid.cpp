#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <random>

#include "PieceGrid.h"

// Random boxes over a 2-D area: every query must report exactly the boxes a scan finds.
BOOST_AUTO_TEST_CASE(queries_match_a_scan) {
  std::mt19937 rng(7);
  std::vector<int> points = {97, 41};
  for (int round = 0; round < 50; ++round) {
    std::vector<int> lohi;
    int n = std::uniform_int_distribution<int>(1, 300)(rng);
    for (int b = 0; b < n; ++b)
      for (int d = 0; d < 2; ++d) {
        int lo = std::uniform_int_distribution<int>(0, points[d] - 1)(rng);
        int hi = std::min(points[d] - 1, lo + std::uniform_int_distribution<int>(0, 20)(rng));
        lohi.push_back(lo);
        lohi.push_back(hi);
      }
    PieceGrid grid;
    grid.build(points, lohi);
    BOOST_CHECK_EQUAL(grid.boxCount(), static_cast<size_t>(n));
    for (int q = 0; q < 20; ++q) {
      int lo[2], hi[2];
      for (int d = 0; d < 2; ++d) {
        lo[d] = std::uniform_int_distribution<int>(0, points[d] - 1)(rng);
        hi[d] = std::min(points[d] - 1, lo[d] + std::uniform_int_distribution<int>(0, 30)(rng));
      }
      std::vector<uint32_t> got, want;
      grid.forEachIntersecting(lo, hi, [&](uint32_t b) { got.push_back(b); });
      for (int b = 0; b < n; ++b) {
        const int* p = &lohi[4 * b];
        if (p[0] <= hi[0] && p[1] >= lo[0] && p[2] <= hi[1] && p[3] >= lo[1]) want.push_back(b);
      }
      std::sort(got.begin(), got.end());
      BOOST_CHECK(got == want);  // also proves each box is reported once
    }
  }
}

BOOST_AUTO_TEST_CASE(point_lookup) {
  std::vector<int> points = {10};
  std::vector<int> lohi = {0, 3, 4, 4, 5, 9};
  PieceGrid grid;
  grid.build(points, lohi);
  int p = 4;
  BOOST_CHECK_EQUAL(grid.findPoint(&p), 1);
  p = 9;
  BOOST_CHECK_EQUAL(grid.findPoint(&p), 2);
  p = 10;
  BOOST_CHECK_EQUAL(grid.findPoint(&p), -1);
  p = -1;
  BOOST_CHECK_EQUAL(grid.findPoint(&p), -1);
}

BOOST_AUTO_TEST_CASE(boxes_outside_the_domain_are_ignored) {
  std::vector<int> points = {10, 10};
  std::vector<int> lohi = {0, 9, 0, 9, 50, 60, 0, 9, 3, 2, 0, 9, -5, -1, 0, 9};
  PieceGrid grid;
  grid.build(points, lohi);
  int lo[2] = {0, 0}, hi[2] = {9, 9};
  std::vector<uint32_t> got;
  grid.forEachIntersecting(lo, hi, [&](uint32_t b) { got.push_back(b); });
  BOOST_CHECK(got == std::vector<uint32_t>({0}));
  int p[2] = {5, 5};
  BOOST_CHECK_EQUAL(grid.findPoint(p), 0);
}
