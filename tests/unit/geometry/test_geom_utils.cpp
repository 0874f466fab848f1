#include <boost/test/unit_test.hpp>

#include "ConvexHull.h"
#include "GeomUtils.h"

namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(distances) {
  BOOST_TEST(distPointToPoint(0, 0, 3, 4) == 5.0);
  BOOST_TEST(distPointToSeg(0, 0, 10, 0, 5, 5) == 5.0);
  BOOST_TEST(distPointToSeg(0, 0, 10, 0, 13, 4) == 5.0);  // beyond the end: to the vertex
  BOOST_TEST(distPointToLine(0, 0, 10, 0, 13, 4) == 4.0);
  BOOST_TEST(distSegToSeg(0, 0, 10, 0, 0, 3, 10, 3) == 3.0);
  BOOST_TEST(distSegToSeg(0, 0, 10, 10, 0, 10, 10, 0) == 0.0);
}

BOOST_AUTO_TEST_CASE(ray_distance_to_segment) {
  // Heading north from (5,0) meets y=10 after 10 m; heading south never does.
  BOOST_TEST(distPointToSeg(0, 10, 10, 10, 5, 0, 0) == 10.0, tt::tolerance(1e-9));
  BOOST_TEST(distPointToSeg(0, 10, 10, 10, 5, 0, 180) == -1.0);
  double ix = 0, iy = 0;
  BOOST_TEST(raySegIntersect(0, 0, 45, 10, 0, 0, 10, ix, iy));
  BOOST_TEST(ix == 5.0, tt::tolerance(1e-9));
  BOOST_TEST(iy == 5.0, tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(crossings) {
  BOOST_TEST(segmentsCross(0, 0, 10, 10, 0, 10, 10, 0));
  BOOST_TEST(!segmentsCross(0, 0, 1, 1, 2, 2, 3, 3));
  BOOST_TEST(segmentsCross(0, 0, 2, 2, 2, 2, 3, 0));  // touching at an end
  double ix = 0, iy = 0;
  BOOST_TEST(segmentsIntersect(0, 0, 10, 10, 0, 10, 10, 0, ix, iy));
  BOOST_TEST(ix == 5.0, tt::tolerance(1e-9));
  BOOST_TEST(!linesCross(0, 0, 1, 0, 0, 1, 1, 1, ix, iy));
  double rx = 0, ry = 0;
  perpSegIntPt(0, 0, 10, 0, 4, 7, rx, ry);
  BOOST_TEST(rx == 4.0);
  BOOST_TEST(ry == 0.0);
}

BOOST_AUTO_TEST_CASE(projection_and_vectors) {
  double x = 0, y = 0;
  projectPoint(90, 10, 1, 1, x, y);
  BOOST_TEST(x == 11.0, tt::tolerance(1e-9));
  BOOST_TEST(y == 1.0, tt::tolerance(1e-9));
  double deg = 0, mag = 0;
  addVectors(0, 1, 90, 1, deg, mag);
  BOOST_TEST(deg == 45.0, tt::tolerance(1e-9));
  BOOST_TEST(mag == 1.41421356, tt::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(convex_hull_of_points) {
  XYSegList pts;
  pts.add_vertex(0, 0);
  pts.add_vertex(10, 0);
  pts.add_vertex(5, 3);  // interior
  pts.add_vertex(10, 10);
  pts.add_vertex(0, 10);
  XYPolygon hull = convexHull(pts);
  BOOST_TEST(hull.size() == 4u);
  BOOST_TEST(hull.area() == 100.0, tt::tolerance(1e-9));
  XYSegList line;
  line.add_vertex(0, 0);
  line.add_vertex(1, 1);
  BOOST_TEST(convexHull(line).size() == 0u);
}

// A cloud of returns: every point inside or on the hull, every hull vertex one of the points,
// the hull clockwise; collinear and repeated points add no vertex.
BOOST_AUTO_TEST_CASE(convex_hull_of_a_cloud_contains_every_point) {
  XYSegList pts;
  unsigned seed = 7;
  auto next = [&seed] { return (seed = seed * 1103515245u + 12345u) % 1000 / 10.0; };
  for (int i = 0; i < 300; ++i) pts.add_vertex(next(), next());
  for (int i = 0; i < 5; ++i) pts.add_vertex(50, 50);  // repeats
  XYPolygon hull = convexHull(pts);
  BOOST_REQUIRE(hull.size() >= 3u);
  BOOST_TEST(hull.is_convex());
  for (unsigned i = 0; i < pts.size(); ++i)
    BOOST_TEST(hull.contains(pts.get_vx(i), pts.get_vy(i)),
               pts.get_vx(i) << "," << pts.get_vy(i) << " outside the hull");
  double twice_area = 0;  // shoelace: negative for clockwise
  for (unsigned i = 0; i < hull.size(); ++i) {
    const unsigned j = (i + 1) % hull.size();
    twice_area += hull.get_vx(i) * hull.get_vy(j) - hull.get_vx(j) * hull.get_vy(i);
  }
  BOOST_TEST(twice_area < 0);

  XYSegList square;  // corners plus points along the edges
  for (double t = 0; t <= 10; t += 2.5) {
    square.add_vertex(t, 0);
    square.add_vertex(10, t);
    square.add_vertex(10 - t, 10);
    square.add_vertex(0, 10 - t);
  }
  BOOST_TEST(convexHull(square).size() == 4u);
  XYSegList collinear;
  for (int i = 0; i < 5; ++i) collinear.add_vertex(i, 2 * i);
  BOOST_TEST(convexHull(collinear).size() == 0u);
}
