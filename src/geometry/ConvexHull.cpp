// Andrew's monotone chain: sort the points, then build the lower and upper chains, keeping
// only right turns. O(n log n), exact for the collinear and duplicate cases that obstacle
// returns are full of (collinear points on an edge are dropped).
#include "ConvexHull.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace {
using Pt = std::pair<double, double>;

// > 0 when o -> a -> b turns counter-clockwise.
double cross(const Pt& o, const Pt& a, const Pt& b) {
  return (a.first - o.first) * (b.second - o.second) - (a.second - o.second) * (b.first - o.first);
}
}  // namespace

XYPolygon convexHull(const XYSegList& points) {
  std::vector<Pt> pts;
  pts.reserve(points.size());
  for (unsigned int i = 0; i < points.size(); ++i)
    pts.emplace_back(points.get_vx(i), points.get_vy(i));
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return XYPolygon();

  // Clockwise, as Boost.Geometry's default polygons (and our earlier hulls) were: the upper
  // chain left to right, then the lower chain right to left.
  std::vector<Pt> hull(2 * pts.size());
  size_t k = 0;
  for (const Pt& p : pts) {  // upper chain: keep clockwise (right) turns only
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) >= 0) --k;
    hull[k++] = p;
  }
  for (size_t i = pts.size() - 1, upper = k + 1; i-- > 0;) {  // lower chain, back
    while (k >= upper && cross(hull[k - 2], hull[k - 1], pts[i]) >= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);  // the last point is the first again
  XYPolygon out;
  for (const Pt& p : hull) out.add_vertex(p.first, p.second);
  if (hull.size() < 3 || !out.is_convex()) return XYPolygon();
  return out;
}
