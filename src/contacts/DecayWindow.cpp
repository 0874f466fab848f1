#include "DecayWindow.h"

#include <algorithm>
#include <cmath>

#include "MBUtils.h"
#include "RelativeMotion.h"

bool DecayWindow::set(const std::string& text) {
  std::string rest = text;
  const std::string first = stripBlankEnds(biteStringX(rest, ','));
  const std::string second = stripBlankEnds(rest);
  double a = 0, b = 0;
  if (!isNumber(first, false) || !isNumber(second, false)) return false;
  a = std::stod(first);
  b = std::stod(second);
  if (!std::isfinite(a) || !std::isfinite(b) || a < 0 || b < a) return false;
  start = a;
  end = b;
  return true;
}

std::string DecayWindow::spec() const {
  return doubleToStringX(start) + "," + doubleToStringX(end);
}

MotionState extrapolate(const MotionState& reported, double elapsed, const DecayWindow& decay) {
  const double t = std::max(0.0, elapsed);
  const double v = reported.speed;
  double distance = 0;
  double speed_now = v;
  if (t <= decay.start) {
    distance = v * t;
  } else if (t < decay.end) {
    // The speed falls linearly from v at `start` to 0 at `end`: the distance is the area
    // under that ramp.
    const double span = decay.end - decay.start;
    const double into = t - decay.start;
    speed_now = v * (1 - into / span);
    distance = v * decay.start + (v + speed_now) / 2 * into;
  } else {
    distance = v * decay.start + v * (decay.end - decay.start) / 2;
    speed_now = 0;
  }
  MotionState out = advanced({reported.x, reported.y, reported.heading, 1}, distance);
  out.speed = speed_now;
  return out;
}
