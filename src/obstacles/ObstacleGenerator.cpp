#include "ObstacleGenerator.h"

#include "ObstacleGeometry.h"

std::string checkGenSpec(const ObstacleGenSpec& spec) {
  if (spec.region.size() < 3 || !spec.region.is_convex()) return "the region is not convex";
  if (spec.min_size <= 0) return "min_size must be > 0";
  if (spec.max_size < spec.min_size) return "max_size is less than min_size";
  if (spec.min_range < 0) return "min_range must be >= 0";
  if (spec.snap < 0) return "the snap must be >= 0";
  return "";
}

std::vector<ObstacleSpec> generateObstacles(const ObstacleGenSpec& spec, std::mt19937& rng) {
  std::vector<ObstacleSpec> out;
  if (!checkGenSpec(spec).empty()) return out;
  const XYPolygon& region = spec.region;
  std::uniform_real_distribution<double> px(region.get_min_x(), region.get_max_x());
  std::uniform_real_distribution<double> py(region.get_min_y(), region.get_max_y());
  std::uniform_real_distribution<double> size(spec.min_size, spec.max_size);
  while (out.size() < spec.amount) {
    bool placed = false;
    for (unsigned int t = 0; t < spec.tries && !placed; ++t) {
      XYPolygon poly = octagon(px(rng), py(rng), size(rng), spec.snap);
      // Rounding a small octagon may bend it out of convexity.
      if (!poly.is_convex() || !region.contains(poly)) continue;
      bool clear = true;
      for (const ObstacleSpec& o : out)
        if (polygonDistance(poly, o.poly) < spec.min_range) clear = false;
      if (!clear) continue;
      poly.set_label("ob_" + std::to_string(spec.first_id + out.size()));
      out.push_back(ObstacleSpec{poly, -1});
      placed = true;
    }
    if (!placed) break;
  }
  return out;
}
