#include "LegEfficiency.h"

#include <algorithm>
#include <cmath>

namespace {
double percent(double straight, double travelled) {
  // A leg with no travel (reached where it started) wasted nothing.
  if (travelled <= 0) return 100;
  return std::min(100.0, 100 * straight / travelled);
}
}  // namespace

void LegEfficiency::startLeg(double x, double y, double time) {
  m_started = true;
  m_start_x = m_last_x = x;
  m_start_y = m_last_y = y;
  m_start_time = time;
  m_leg_dist = 0;
}

void LegEfficiency::update(double x, double y, double time) {
  if (!m_started) {
    startLeg(x, y, time);
    return;
  }
  m_leg_dist += std::hypot(x - m_last_x, y - m_last_y);
  m_last_x = x;
  m_last_y = y;
}

LegEfficiency::Report LegEfficiency::finishLeg(double x, double y, double time) {
  update(x, y, time);
  const double straight = std::hypot(x - m_start_x, y - m_start_y);
  Report r;
  r.leg_dist = m_leg_dist;
  r.leg_time = std::max(0.0, time - m_start_time);
  r.leg_eff = percent(straight, m_leg_dist);
  m_all_dist += m_leg_dist;
  m_all_time += r.leg_time;
  m_all_straight += straight;
  r.all_dist = m_all_dist;
  r.all_time = m_all_time;
  r.all_eff = percent(m_all_straight, m_all_dist);
  startLeg(x, y, time);
  return r;
}
