#include "RelativeMotion.h"

#include <cmath>

#include "AngleUtils.h"

namespace {

struct Velocity {
  double vx;
  double vy;
};

Velocity velocityOf(const MotionState& m) {
  const double rad = degToRadians(m.heading);
  return {std::sin(rad) * m.speed, std::cos(rad) * m.speed};
}

}  // namespace

double rangeBetween(const MotionState& a, const MotionState& b) {
  return std::hypot(b.x - a.x, b.y - a.y);
}

double rangeRate(const MotionState& a, const MotionState& b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double range = std::hypot(dx, dy);
  const Velocity va = velocityOf(a), vb = velocityOf(b);
  const double wx = vb.vx - va.vx, wy = vb.vy - va.vy;
  // Coincident points: the range grows at the relative speed, whatever the direction.
  if (range < 1e-9) return std::hypot(wx, wy);
  return (dx * wx + dy * wy) / range;
}

double bearingRate(const MotionState& a, const MotionState& b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double r2 = dx * dx + dy * dy;
  if (r2 < 1e-18) return 0;
  const Velocity va = velocityOf(a), vb = velocityOf(b);
  const double wx = vb.vx - va.vx, wy = vb.vy - va.vy;
  // The compass bearing is atan2(dx, dy); its derivative is (dy*dx' - dx*dy') / r^2.
  return radToDegrees((dy * wx - dx * wy) / r2);
}

double relativeBearing(const MotionState& from, double x, double y) {
  return angle360(relAng(from.x, from.y, x, y) - from.heading);
}

double speedTowards(const MotionState& mover, double x, double y) {
  if (mover.x == x && mover.y == y) return 0;
  return speedInHeading(mover.heading, mover.speed, relAng(mover.x, mover.y, x, y));
}

MotionState advanced(const MotionState& m, double seconds) {
  const Velocity v = velocityOf(m);
  return {m.x + v.vx * seconds, m.y + v.vy * seconds, m.heading, m.speed};
}
