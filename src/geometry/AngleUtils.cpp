#include "AngleUtils.h"

#include <cmath>
#include <numbers>

double angle360(double degrees) {
  if (!std::isfinite(degrees)) return 0;
  double a = std::fmod(degrees, 360.0);
  if (a < 0) a += 360.0;
  if (a >= 360.0) a = 0;  // fmod of tiny negatives can round up to 360
  return a;
}

double angle180(double degrees) {
  double a = angle360(degrees);
  return (a > 180.0) ? a - 360.0 : a;
}

double degToRadians(double degrees) { return degrees * std::numbers::pi / 180.0; }
double radToDegrees(double radians) { return radians * 180.0 / std::numbers::pi; }

double radAngleWrap(double radians) { return degToRadians(angle180(radToDegrees(radians))); }

double headingToRadians(double heading) { return degToRadians(angle180(90.0 - heading)); }
double radToHeading(double radians) { return angle360(90.0 - radToDegrees(radians)); }

double relAng(double xa, double ya, double xb, double yb) {
  const double dx = xb - xa;
  const double dy = yb - ya;
  if (dx == 0 && dy == 0) return 0;
  return angle360(radToDegrees(std::atan2(dx, dy)));
}

double angleDiff(double a, double b) {
  const double d = std::fabs(angle360(a) - angle360(b));
  return (d > 180.0) ? 360.0 - d : d;
}

double headingDelta(double a, double b) { return angle180(b - a); }

double aspectDiff(double a, double b) {
  const double d1 = angleDiff(a, b);
  const double d2 = angleDiff(a, b + 180.0);
  return (d1 < d2) ? d1 : d2;
}

bool containsAngle(double a, double b, double q) {
  const double span = headingDelta(a, b);
  const double part = headingDelta(a, q);
  if (span >= 0) return part >= 0 && part <= span;
  return part <= 0 && part >= span;
}

double speedInHeading(double heading, double speed, double along) {
  return speed * std::cos(degToRadians(angleDiff(heading, along)));
}

double headingAverage(double a, double b) {
  const double s = std::sin(degToRadians(a)) + std::sin(degToRadians(b));
  const double c = std::cos(degToRadians(a)) + std::cos(degToRadians(b));
  if (s == 0 && c == 0) return angle360(a);  // opposite headings: no mean, keep the first
  return angle360(radToDegrees(std::atan2(s, c)));
}
