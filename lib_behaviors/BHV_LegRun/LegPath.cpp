#include "LegPath.h"

#include <cmath>

#include "AngleUtils.h"
#include "GeomUtils.h"

std::vector<XYPoint> keyholeTurn(const XYPoint& start, const XYPoint& end, double radius,
                                 bool starboard) {
  std::vector<XYPoint> points;
  if (radius <= 0) return points;
  const double leg_hdg = relAng(start.x(), start.y(), end.x(), end.y());
  double cx = 0;
  double cy = 0;
  projectPoint(leg_hdg, radius, end.x(), end.y(), cx, cy);
  // `end` is at bearing leg_hdg+180 from the centre; going round clockwise (starboard)
  // the bearing from the centre grows.
  const double from = leg_hdg + 180;
  for (int step = 1; step <= 8; ++step) {
    const double bearing = from + (starboard ? 45.0 : -45.0) * step;
    double x = 0;
    double y = 0;
    projectPoint(angle360(bearing), radius, cx, cy, x, y);
    points.emplace_back(x, y);
  }
  return points;
}

double legFraction(const XYPoint& start, const XYPoint& end, double x, double y) {
  const double dx = end.x() - start.x();
  const double dy = end.y() - start.y();
  const double len2 = dx * dx + dy * dy;
  if (len2 <= 0) return 1;
  return ((x - start.x()) * dx + (y - start.y()) * dy) / len2;
}
