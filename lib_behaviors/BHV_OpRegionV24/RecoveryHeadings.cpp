#include "RecoveryHeadings.h"

#include <algorithm>

std::vector<double> recoveryHeadingUtilities(const XYPolygon& poly, double x, double y,
                                             const std::vector<double>& headings) {
  std::vector<double> range;
  double r_min = -1;
  double r_max = -1;
  for (double h : headings) {
    const double r = poly.dist_to_poly(x, y, h);
    range.push_back(r);
    if (r < 0) continue;
    r_min = r_min < 0 ? r : std::min(r_min, r);
    r_max = std::max(r_max, r);
  }
  std::vector<double> utility;
  for (double r : range) {
    if (r < 0) {
      utility.push_back(0);
    } else if (r_max - r_min <= 0) {
      utility.push_back(100);
    } else {
      utility.push_back((r_max - r) / (r_max - r_min) * 100);
    }
  }
  return utility;
}
