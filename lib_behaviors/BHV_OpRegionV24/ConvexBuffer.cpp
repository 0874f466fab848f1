#include "ConvexBuffer.h"

#include <cmath>

XYPolygon bufferConvexPolygon(const XYPolygon& poly, double distance) {
  if (distance <= 0 || poly.size() < 3) return poly;
  const unsigned int n = poly.size();
  // The outward normal of an edge is its direction turned away from the inside.
  const double side = poly.is_clockwise() ? -1 : 1;
  auto normal_angle = [&](unsigned int i) {
    const unsigned int j = (i + 1) % n;
    const double dx = poly.get_vx(j) - poly.get_vx(i);
    const double dy = poly.get_vy(j) - poly.get_vy(i);
    return std::atan2(-side * dx, side * dy);
  };
  XYPolygon out;
  constexpr double kStep = 30 * M_PI / 180;
  for (unsigned int i = 0; i < n; ++i) {
    const double from = normal_angle((i + n - 1) % n);  // of the edge arriving at vertex i
    double turn = std::remainder(normal_angle(i) - from, 2 * M_PI);
    const int steps = std::max(1, static_cast<int>(std::ceil(std::fabs(turn) / kStep - 1e-9)));
    for (int k = 0; k <= steps; ++k) {
      const double a = from + turn * k / steps;
      out.add_vertex(poly.get_vx(i) + distance * std::cos(a),
                     poly.get_vy(i) + distance * std::sin(a));
    }
  }
  return out;
}
