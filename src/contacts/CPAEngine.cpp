#include "CPAEngine.h"

#include <cmath>

#include "AngleUtils.h"

namespace {

void velocity(double heading, double speed, double& vx, double& vy) {
  const double rad = degToRadians(heading);
  vx = std::sin(rad) * speed;
  vy = std::cos(rad) * speed;
}

}  // namespace

CPAEngine::CPAEngine(const MotionState& ownship, const MotionState& contact)
    : m_os(ownship), m_cn(contact) {
  m_px = contact.x - ownship.x;
  m_py = contact.y - ownship.y;
  velocity(contact.heading, contact.speed, m_cvx, m_cvy);
  m_range = std::hypot(m_px, m_py);
}

double CPAEngine::timeOfCPA(double wx, double wy, double time_on_leg) const {
  // Relative motion of the contact seen from ownship: p + w t, closest where the derivative
  // of |p + w t|^2 vanishes, t = -(p.w)/(w.w), clipped to the leg.
  const double ww = wx * wx + wy * wy;
  double t = ww > 1e-12 ? -(m_px * wx + m_py * wy) / ww : 0;
  if (t < 0) t = 0;
  if (time_on_leg >= 0 && t > time_on_leg) t = time_on_leg;
  return t;
}

double CPAEngine::evalCPAByVelocity(double os_vx, double os_vy, double time_on_leg) const {
  const double wx = m_cvx - os_vx;
  const double wy = m_cvy - os_vy;
  const double t = timeOfCPA(wx, wy, time_on_leg);
  const double dx = m_px + wx * t;
  const double dy = m_py + wy * t;
  return std::sqrt(dx * dx + dy * dy);
}

double CPAEngine::evalCPA(double osh, double osv, double time_on_leg) const {
  double vx = 0, vy = 0;
  velocity(osh, osv, vx, vy);
  return evalCPAByVelocity(vx, vy, time_on_leg);
}

double CPAEngine::evalTimeCPA(double osh, double osv, double time_on_leg) const {
  double vx = 0, vy = 0;
  velocity(osh, osv, vx, vy);
  return timeOfCPA(m_cvx - vx, m_cvy - vy, time_on_leg);
}

double CPAEngine::cpaOnPresentLeg(double time_on_leg) const {
  return evalCPA(m_os.heading, m_os.speed, time_on_leg);
}

bool CPAEngine::crossesLine(double ovx, double ovy, double time_on_leg, int ahead,
                            double& along) const {
  // In the contact's frame: u along its heading, s to its starboard. Ownship starts at q and
  // moves with w (its velocity less the contact's).
  double ux = 0, uy = 0;
  velocity(m_cn.heading, 1, ux, uy);
  const double sx = uy, sy = -ux;
  const double qx = -m_px, qy = -m_py;
  const double wx = ovx - m_cvx, wy = ovy - m_cvy;
  const double s0 = qx * sx + qy * sy;
  const double sdot = wx * sx + wy * sy;
  if (std::fabs(sdot) < 1e-12) return false;
  const double t = -s0 / sdot;
  if (t < 0 || (time_on_leg >= 0 && t > time_on_leg)) return false;
  const double a = (qx + wx * t) * ux + (qy + wy * t) * uy;
  if (a * ahead <= 0) return false;
  along = std::fabs(a);
  return true;
}

bool CPAEngine::crossesBowByVelocity(double os_vx, double os_vy, double time_on_leg,
                                     double& range_ahead) const {
  return crossesLine(os_vx, os_vy, time_on_leg, 1, range_ahead);
}

bool CPAEngine::crossesBow(double osh, double osv, double time_on_leg, double& range_ahead) const {
  double vx = 0, vy = 0;
  velocity(osh, osv, vx, vy);
  return crossesLine(vx, vy, time_on_leg, 1, range_ahead);
}

bool CPAEngine::crossesStern(double osh, double osv, double time_on_leg) const {
  double vx = 0, vy = 0, along = 0;
  velocity(osh, osv, vx, vy);
  return crossesLine(vx, vy, time_on_leg, -1, along);
}

double CPAEngine::lateralAtCPA(double sin_h, double cos_h, double os_vx, double os_vy,
                               double time_on_leg) const {
  const double wx = m_cvx - os_vx;
  const double wy = m_cvy - os_vy;
  const double t = timeOfCPA(wx, wy, time_on_leg);
  const double dx = m_px + wx * t;
  const double dy = m_py + wy * t;
  // Starboard of heading (sin h, cos h) is (cos h, -sin h).
  return dx * cos_h - dy * sin_h;
}
