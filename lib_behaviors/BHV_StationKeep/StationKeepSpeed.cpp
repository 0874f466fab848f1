#include "StationKeepSpeed.h"

#include <algorithm>

void StationKeepSpeed::reconcile() {
  if (inner_radius > outer_radius) outer_radius = inner_radius;
  transit_speed = std::max(transit_speed, outer_speed);
}

double StationKeepSpeed::desiredSpeed(double range) const {
  StationKeepSpeed s = *this;
  s.reconcile();
  if (range <= s.inner_radius) return 0;
  if (range > s.outer_radius) return s.transit_speed;
  // inner < range <= outer, so the span is positive here.
  return s.outer_speed * (range - s.inner_radius) / (s.outer_radius - s.inner_radius);
}
