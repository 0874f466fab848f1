#include "StationPoint.h"

#include <algorithm>

void StationPoint::setSwingTime(double secs) { m_swing_time = std::clamp(secs, 0.0, 60.0); }

void StationPoint::setCenterActivate(bool v) {
  if (v && !m_center_activate) m_center.reset();
  m_center_activate = v;
}

std::optional<std::pair<double, double>> StationPoint::update(double time, double osx, double osy) {
  if (m_take_present) {
    m_fixed = std::make_pair(osx, osy);
    m_take_present = false;
  }
  if (!m_center_activate) return m_fixed;
  // Until the swing time has passed the point moves with the vehicle, so the speed it
  // still carries on activation does not leave it overshooting the station.
  if (!m_center) m_activate_time = time;
  if (!m_center || time - m_activate_time < m_swing_time) m_center = std::make_pair(osx, osy);
  return m_center;
}
