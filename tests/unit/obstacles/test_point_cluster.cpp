// Sensed points of one obstacle: FIFO bounds, aging, and the polygon they make.
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "PointCluster.h"

namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(hull_of_a_square_with_interior_points_is_the_square) {
  PointCluster c;
  for (auto [x, y] : {std::pair{0.0, 0.0},
                      {10.0, 0.0},
                      {5.0, 5.0},
                      {10.0, 10.0},
                      {2.0, 7.0},
                      {0.0, 10.0},
                      {5.0, 0.0}})
    c.addPoint(x, y, 0, 20);
  const XYPolygon hull = c.polygon(ClusterShape{});
  BOOST_REQUIRE(hull.size() == 4u);
  BOOST_TEST(hull.area() == 100, tt::tolerance(1e-9));
  for (auto [x, y] : {std::pair{0.0, 0.0}, {10.0, 0.0}, {10.0, 10.0}, {0.0, 10.0}})
    BOOST_TEST(hull.dist_to_poly(x, y) == 0);
}

BOOST_AUTO_TEST_CASE(too_few_or_collinear_points_make_no_polygon) {
  PointCluster c;
  c.addPoint(0, 0, 0, 20);
  c.addPoint(1, 1, 0, 20);
  BOOST_TEST(c.polygon(ClusterShape{}).size() == 0u);
  c.addPoint(2, 2, 0, 20);
  BOOST_TEST(c.polygon(ClusterShape{}).size() == 0u);
  c.addPoint(2, 0, 0, 20);
  BOOST_TEST(c.polygon(ClusterShape{}).size() == 3u);
}

BOOST_AUTO_TEST_CASE(oldest_points_go_first_by_count_and_by_age) {
  PointCluster c;
  // A far outlier first: once it is pushed out the hull shrinks back.
  c.addPoint(100, 100, 0, 4);
  for (auto [x, y] : {std::pair{0.0, 0.0}, {4.0, 0.0}, {4.0, 4.0}}) c.addPoint(x, y, 1, 4);
  BOOST_TEST(c.polygon(ClusterShape{}).get_max_x() == 100);
  c.addPoint(0, 4, 2, 4);
  BOOST_TEST(c.size() == 4u);
  BOOST_TEST(c.polygon(ClusterShape{}).get_max_x() == 4);
  // Aging: points older than 1.5 s at t=3 (those of t=1) go.
  BOOST_TEST(c.dropOld(3, 1.5));
  BOOST_TEST(c.size() == 1u);
  BOOST_TEST(!c.dropOld(3, 1.5));
  BOOST_TEST(c.dropOld(10, 1.5));
  BOOST_TEST(c.empty());
}

BOOST_AUTO_TEST_CASE(lasso_is_a_regular_polygon_around_the_mean) {
  PointCluster c;
  for (auto [x, y] : {std::pair{10.0, 20.0}, {12.0, 20.0}, {11.0, 23.0}}) c.addPoint(x, y, 0, 20);
  ClusterShape lasso;
  lasso.lasso = true;
  lasso.lasso_points = 8;
  lasso.lasso_radius = 6;
  const XYPolygon p = c.polygon(lasso);
  BOOST_REQUIRE(p.size() == 8u);
  for (unsigned int i = 0; i < 8; ++i)
    BOOST_TEST(std::hypot(p.get_vx(i) - 11, p.get_vy(i) - 21) == 6, tt::tolerance(1e-9));
  // Even one point makes a lasso.
  PointCluster one;
  one.addPoint(0, 0, 0, 20);
  BOOST_TEST(one.polygon(lasso).size() == 8u);
}
