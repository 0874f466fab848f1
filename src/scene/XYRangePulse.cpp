#include "XYRangePulse.h"

#include <algorithm>
#include <cmath>

#include "MBUtils.h"
#include "SpecPairs.h"

std::optional<XYRangePulse::Frame> XYRangePulse::frameAt(double elapsed) const {
  if (elapsed < 0) elapsed = 0;
  if (duration <= 0 || elapsed > duration + linger) return std::nullopt;
  const double grow = std::min(1.0, elapsed / duration);
  return Frame{radius * grow, 1.0 - std::min(1.0, elapsed / (duration + linger))};
}

std::string XYRangePulse::get_spec() const {
  std::string s = "x=" + doubleToStringX(x, 2) + ",y=" + doubleToStringX(y, 2) +
                  ",radius=" + doubleToStringX(radius, 2) +
                  ",duration=" + doubleToStringX(duration, 2) + ",fill=" + doubleToStringX(fill, 2);
  if (linger > 0) s += ",linger=" + doubleToStringX(linger, 2);
  return s + get_spec_common();
}

std::optional<XYRangePulse> stringToRangePulse(const std::string& spec) {
  XYRangePulse p;
  bool x = false, y = false, r = false;
  for (const SpecPair& pair : splitSpecPairs(spec)) {
    double d = 0;
    const bool num = setDoubleOnString(d, pair.value) && std::isfinite(d);
    if (pair.param == "x" && num) {
      p.x = d;
      x = true;
    } else if (pair.param == "y" && num) {
      p.y = d;
      y = true;
    } else if (pair.param == "radius" && num && d >= 0) {
      p.radius = d;
      r = true;
    } else if (pair.param == "duration" && num && d >= 0) {
      p.duration = d;
    } else if (pair.param == "fill" && num) {
      p.fill = std::clamp(d, 0.0, 1.0);
    } else if (pair.param == "linger" && num && d >= 0) {
      p.linger = d;
    } else if (!p.set_param(pair.param, pair.value)) {
      return std::nullopt;
    }
  }
  if (!x || !y || !r) return std::nullopt;
  return p;
}
