#include "GeomUtils.h"

#include <algorithm>
#include <cmath>

#include "AngleUtils.h"

namespace {
// Tolerance for "on the segment" tests; coordinates are metres, so this is far below any
// meaningful distance yet above double rounding for ops-area sized numbers.
constexpr double kEps = 1e-9;
}  // namespace

double distPointToPoint(double x1, double y1, double x2, double y2) {
  return std::hypot(x2 - x1, y2 - y1);
}

void perpSegIntPt(double x1, double y1, double x2, double y2, double qx, double qy, double& rx,
                  double& ry) {
  const double dx = x2 - x1;
  const double dy = y2 - y1;
  const double len2 = dx * dx + dy * dy;
  double t = (len2 > 0) ? ((qx - x1) * dx + (qy - y1) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  rx = x1 + t * dx;
  ry = y1 + t * dy;
}

void perpLineIntPt(double x1, double y1, double x2, double y2, double qx, double qy, double& rx,
                   double& ry) {
  const double dx = x2 - x1;
  const double dy = y2 - y1;
  const double len2 = dx * dx + dy * dy;
  const double t = (len2 > 0) ? ((qx - x1) * dx + (qy - y1) * dy) / len2 : 0;
  rx = x1 + t * dx;
  ry = y1 + t * dy;
}

double distPointToSeg(double x1, double y1, double x2, double y2, double px, double py) {
  double rx = 0;
  double ry = 0;
  perpSegIntPt(x1, y1, x2, y2, px, py, rx, ry);
  return distPointToPoint(px, py, rx, ry);
}

double distPointToLine(double x1, double y1, double x2, double y2, double px, double py) {
  double rx = 0;
  double ry = 0;
  perpLineIntPt(x1, y1, x2, y2, px, py, rx, ry);
  return distPointToPoint(px, py, rx, ry);
}

double distPointToSeg(double x1, double y1, double x2, double y2, double px, double py,
                      double ang) {
  double ix = 0;
  double iy = 0;
  if (!raySegIntersect(px, py, ang, x1, y1, x2, y2, ix, iy)) return -1;
  return distPointToPoint(px, py, ix, iy);
}

double signedArea2(double ax, double ay, double bx, double by, double cx, double cy) {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

namespace {
bool onSegment(double x1, double y1, double x2, double y2, double px, double py) {
  return px >= std::min(x1, x2) - kEps && px <= std::max(x1, x2) + kEps &&
         py >= std::min(y1, y2) - kEps && py <= std::max(y1, y2) + kEps;
}
int orientation(double ax, double ay, double bx, double by, double cx, double cy) {
  const double a = signedArea2(ax, ay, bx, by, cx, cy);
  if (std::fabs(a) <= kEps) return 0;
  return (a > 0) ? 1 : -1;
}
}  // namespace

bool segmentsCross(double x1, double y1, double x2, double y2, double x3, double y3, double x4,
                   double y4) {
  const int o1 = orientation(x1, y1, x2, y2, x3, y3);
  const int o2 = orientation(x1, y1, x2, y2, x4, y4);
  const int o3 = orientation(x3, y3, x4, y4, x1, y1);
  const int o4 = orientation(x3, y3, x4, y4, x2, y2);
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && onSegment(x1, y1, x2, y2, x3, y3)) return true;
  if (o2 == 0 && onSegment(x1, y1, x2, y2, x4, y4)) return true;
  if (o3 == 0 && onSegment(x3, y3, x4, y4, x1, y1)) return true;
  if (o4 == 0 && onSegment(x3, y3, x4, y4, x2, y2)) return true;
  return false;
}

bool linesCross(double x1, double y1, double x2, double y2, double x3, double y3, double x4,
                double y4, double& ix, double& iy) {
  const double d = (x2 - x1) * (y4 - y3) - (y2 - y1) * (x4 - x3);
  if (std::fabs(d) <= kEps * kEps) return false;
  const double t = ((x3 - x1) * (y4 - y3) - (y3 - y1) * (x4 - x3)) / d;
  ix = x1 + t * (x2 - x1);
  iy = y1 + t * (y2 - y1);
  return true;
}

bool segmentsIntersect(double x1, double y1, double x2, double y2, double x3, double y3, double x4,
                       double y4, double& ix, double& iy) {
  if (!segmentsCross(x1, y1, x2, y2, x3, y3, x4, y4)) return false;
  if (linesCross(x1, y1, x2, y2, x3, y3, x4, y4, ix, iy)) return true;
  // Collinear overlap: of the overlap's candidate ends, take the one nearest (x1,y1).
  const double cand[4][2] = {{x1, y1}, {x2, y2}, {x3, y3}, {x4, y4}};
  double best = -1;
  for (const auto& c : cand) {
    if (!onSegment(x1, y1, x2, y2, c[0], c[1]) || !onSegment(x3, y3, x4, y4, c[0], c[1])) continue;
    const double d = distPointToPoint(x1, y1, c[0], c[1]);
    if (best < 0 || d < best) {
      best = d;
      ix = c[0];
      iy = c[1];
    }
  }
  return best >= 0;
}

bool raySegIntersect(double rx, double ry, double ang, double x1, double y1, double x2, double y2,
                     double& ix, double& iy) {
  // Parametrise the ray as r + t*u (t >= 0) and the segment as a + s*(b-a), s in [0,1].
  const double ux = std::sin(degToRadians(ang));
  const double uy = std::cos(degToRadians(ang));
  const double sx = x2 - x1;
  const double sy = y2 - y1;
  const double denom = ux * sy - uy * sx;
  if (std::fabs(denom) <= kEps) {
    // Parallel: it only meets the segment if collinear; then the nearest end ahead.
    if (std::fabs((x1 - rx) * uy - (y1 - ry) * ux) > kEps) return false;
    const double t1 = (x1 - rx) * ux + (y1 - ry) * uy;
    const double t2 = (x2 - rx) * ux + (y2 - ry) * uy;
    if (t1 < 0 && t2 < 0) return false;
    double t = (t1 < 0 || t2 < 0) ? 0 : std::min(t1, t2);
    ix = rx + t * ux;
    iy = ry + t * uy;
    return true;
  }
  const double t = ((x1 - rx) * sy - (y1 - ry) * sx) / denom;
  const double s = ((x1 - rx) * uy - (y1 - ry) * ux) / denom;
  if (t < -kEps || s < -kEps || s > 1 + kEps) return false;
  ix = rx + t * ux;
  iy = ry + t * uy;
  return true;
}

double distSegToSeg(double x1, double y1, double x2, double y2, double x3, double y3, double x4,
                    double y4) {
  if (segmentsCross(x1, y1, x2, y2, x3, y3, x4, y4)) return 0;
  return std::min({distPointToSeg(x1, y1, x2, y2, x3, y3), distPointToSeg(x1, y1, x2, y2, x4, y4),
                   distPointToSeg(x3, y3, x4, y4, x1, y1), distPointToSeg(x3, y3, x4, y4, x2, y2)});
}

void projectPoint(double ang, double dist, double cx, double cy, double& rx, double& ry) {
  const double r = degToRadians(ang);
  rx = cx + std::sin(r) * dist;
  ry = cy + std::cos(r) * dist;
}

void addVectors(double deg1, double mag1, double deg2, double mag2, double& rdeg, double& rmag) {
  const double x = std::sin(degToRadians(deg1)) * mag1 + std::sin(degToRadians(deg2)) * mag2;
  const double y = std::cos(degToRadians(deg1)) * mag1 + std::cos(degToRadians(deg2)) * mag2;
  rmag = std::hypot(x, y);
  rdeg = relAng(0, 0, x, y);
}
