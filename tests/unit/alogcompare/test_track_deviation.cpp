#include <boost/test/unit_test.hpp>
#include <cmath>

#include "TrackDeviation.h"

BOOST_AUTO_TEST_CASE(distance_to_the_other_path_not_the_other_time) {
  // B drives the same straight line at half the speed: no deviation at all.
  std::vector<TrackPoint> a, b;
  for (int i = 0; i <= 10; ++i) a.push_back({double(i), 10.0 * i, 0});
  for (int i = 0; i <= 20; ++i) b.push_back({double(i), 5.0 * i, 0});
  BOOST_CHECK_SMALL(trackDeviation(a, b).max, 1e-9);
  BOOST_CHECK_SMALL(trackDeviation(b, a).max, 1e-9);
  // A point 3 m off the middle of a segment is 3 m away, not the distance to a vertex.
  std::vector<TrackPoint> c = {{0, 0, 0}, {1, 100, 0}};
  std::vector<TrackPoint> d = {{0, 50, 3}};
  const TrackDeviation dev = trackDeviation(d, c);
  BOOST_CHECK_CLOSE(dev.max, 3, 1e-9);
  BOOST_CHECK_CLOSE(dev.worst.x, 50, 1e-9);
  // The mean over the points.
  std::vector<TrackPoint> e = {{0, 0, 1}, {1, 50, 3}};
  BOOST_CHECK_CLOSE(trackDeviation(e, c).mean, 2, 1e-9);
}

BOOST_AUTO_TEST_CASE(position_at_a_time_interpolates) {
  std::vector<TrackPoint> t = {{0, 0, 0}, {2, 10, 20}};
  const auto p = positionAt(t, 1);
  BOOST_REQUIRE(p);
  BOOST_CHECK_CLOSE(p->x, 5, 1e-9);
  BOOST_CHECK_CLOSE(p->y, 10, 1e-9);
  BOOST_CHECK(!positionAt(t, 3));
  BOOST_CHECK(!positionAt({}, 0));
}
