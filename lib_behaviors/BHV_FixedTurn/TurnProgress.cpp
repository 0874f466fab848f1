#include "TurnProgress.h"

#include <cmath>

#include "AngleUtils.h"

void TurnProgress::update(double heading, std::optional<double> x, std::optional<double> y) {
  if (m_last_heading) {
    const double delta = angle180(heading - *m_last_heading);
    m_degrees += m_port ? -delta : delta;
  }
  m_last_heading = heading;
  if (x && y) {
    if (m_last_x && m_last_y) m_distance += std::hypot(*x - *m_last_x, *y - *m_last_y);
    m_last_x = x;
    m_last_y = y;
  }
}

std::optional<double> TurnProgress::radius() const {
  if (m_degrees <= 0 || m_distance <= 0) return std::nullopt;
  return m_distance / degToRadians(m_degrees);
}
