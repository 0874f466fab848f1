#include "CPA.h"

#include <cmath>

#include "AngleUtils.h"

CPAResult computeCPA(double osx, double osy, double osh, double osv, double cnx, double cny,
                     double cnh, double cnv, double max_time) {
  // Relative position and velocity of the contact seen from ownship; the range is minimal
  // where d/dt |p + v t|^2 = 0, i.e. t = -(p.v)/(v.v), clipped to the allowed window.
  const double px = cnx - osx;
  const double py = cny - osy;
  const double vx = std::sin(degToRadians(cnh)) * cnv - std::sin(degToRadians(osh)) * osv;
  const double vy = std::cos(degToRadians(cnh)) * cnv - std::cos(degToRadians(osh)) * osv;
  const double vv = vx * vx + vy * vy;
  double t = (vv > 1e-12) ? -(px * vx + py * vy) / vv : 0;
  if (t < 0) t = 0;
  if (max_time >= 0 && t > max_time) t = max_time;
  CPAResult r;
  r.time = t;
  r.range = std::hypot(px + vx * t, py + vy * t);
  return r;
}

CPAResult computeCPAToPoint(double osx, double osy, double osh, double osv, double px, double py,
                            double max_time) {
  return computeCPA(osx, osy, osh, osv, px, py, 0, 0, max_time);
}
