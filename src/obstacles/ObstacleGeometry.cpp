#include "ObstacleGeometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "SnapValue.h"

XYPolygon bufferedPolygon(const XYPolygon& poly, double dist) {
  XYPolygon out;
  const unsigned int n = poly.size();
  if (n < 3 || dist <= 0) {
    for (unsigned int i = 0; i < n; ++i) out.add_vertex(poly.get_vx(i), poly.get_vy(i));
    return out;
  }
  // Outward is to the left of each edge for a clockwise polygon, to the right otherwise.
  const double side = poly.is_clockwise() ? 1 : -1;
  for (unsigned int i = 0; i < n; ++i) {
    // The edge that ends at vertex i, then the one that starts there.
    for (unsigned int e : {(i + n - 1) % n, i}) {
      double x1, y1, x2, y2;
      poly.get_edge(e, x1, y1, x2, y2);
      const double len = std::hypot(x2 - x1, y2 - y1);
      if (len <= 0) continue;
      const double nx = -side * (y2 - y1) / len, ny = side * (x2 - x1) / len;
      const double vx = poly.get_vx(i), vy = poly.get_vy(i);
      out.add_vertex(vx + nx * dist, vy + ny * dist);
    }
  }
  return out;
}

double polygonDistance(const XYPolygon& a, const XYPolygon& b) {
  if (a.size() == 0 || b.size() == 0) return -1;
  if (a.intersects(b)) return 0;
  double best = -1;
  auto consider = [&best](double d) { best = best < 0 ? d : std::min(best, d); };
  for (unsigned int i = 0; i < a.size(); ++i) consider(b.dist_to_poly(a.get_vx(i), a.get_vy(i)));
  for (unsigned int i = 0; i < b.size(); ++i) consider(a.dist_to_poly(b.get_vx(i), b.get_vy(i)));
  return best;
}

XYPolygon octagon(double x, double y, double radius, double snap) {
  XYPolygon out;
  for (int k = 0; k < 8; ++k) {
    const double bearing = (22.5 + 45.0 * k) * std::numbers::pi / 180;
    double vx = x + radius * std::sin(bearing);
    double vy = y + radius * std::cos(bearing);
    if (snap > 0) {
      vx = snapValue(vx, snap);
      vy = snapValue(vy, snap);
    }
    out.add_vertex(vx, vy);
  }
  return out;
}
