// The one translation unit that instantiates Boost.Geometry, to keep its compile cost here.
#include "ConvexHull.h"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/multi_point.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;

XYPolygon convexHull(const XYSegList& points) {
  bg::model::multi_point<BPoint> mp;
  for (unsigned int i = 0; i < points.size(); ++i)
    mp.emplace_back(points.get_vx(i), points.get_vy(i));
  bg::model::polygon<BPoint> hull;
  bg::convex_hull(mp, hull);
  XYPolygon out;
  const auto& ring = hull.outer();
  // Boost closes the ring (last == first); our polygons are implicitly closed.
  for (size_t i = 0; i + 1 < ring.size(); ++i) out.add_vertex(ring[i].x(), ring[i].y());
  if (!out.is_convex()) return XYPolygon();
  return out;
}
