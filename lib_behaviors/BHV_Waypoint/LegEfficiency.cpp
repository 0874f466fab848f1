#include "LegEfficiency.h"

#include <algorithm>
#include <cmath>

#include "MBUtils.h"

std::string LegEfficiency::Measure::summary() const {
  return "linear_dist=" + doubleToStringX(linear_dist, 1) +
         ", odo_dist=" + doubleToStringX(odo_dist, 1) +
         ", efficiency_dist=" + doubleToStringX(effDist(), 3) +
         ", linear_time=" + doubleToStringX(linear_time, 1) +
         ", odo_time=" + doubleToStringX(odo_time, 1) +
         ", efficiency_time=" + doubleToStringX(effTime(), 3);
}

std::optional<LegEfficiency::Report> LegEfficiency::arrival(double x, double y, double time,
                                                            double odo, double speed) {
  std::optional<Report> out;
  if (m_started) {
    Report r;
    r.leg.linear_dist = std::hypot(x - m_x, y - m_y);
    r.leg.odo_dist = odo;
    r.leg.linear_time = speed > 0 ? r.leg.linear_dist / speed : 0;
    r.leg.odo_time = std::max(0.0, time - m_time);
    m_all.linear_dist += r.leg.linear_dist;
    m_all.odo_dist += r.leg.odo_dist;
    m_all.linear_time += r.leg.linear_time;
    m_all.odo_time += r.leg.odo_time;
    r.all = m_all;
    out = r;
  }
  m_started = true;
  m_x = x;
  m_y = y;
  m_time = time;
  return out;
}
