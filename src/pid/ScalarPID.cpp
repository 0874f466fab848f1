#include "ScalarPID.h"

#include <algorithm>
#include <cmath>

double ScalarPID::run(double error, double dt) {
  if (!std::isfinite(error)) return 0;
  double derivative = 0;
  if (dt > 0 && std::isfinite(dt)) {
    m_integral += error * dt;
    // Anti-windup: keep the integral's share of the output within integral_limit.
    if (m_gains.ki != 0) {
      const double cap = std::fabs(m_gains.integral_limit / m_gains.ki);
      m_integral = std::clamp(m_integral, -cap, cap);
    } else {
      m_integral = 0;
    }
    if (m_have_prev) derivative = (error - m_prev_error) / dt;
  }
  m_prev_error = error;
  m_have_prev = true;
  const double out = m_gains.kp * error + m_gains.kd * derivative + m_gains.ki * m_integral;
  const double lim = std::fabs(m_gains.output_limit);
  return std::clamp(out, -lim, lim);
}

void ScalarPID::reset() {
  m_integral = 0;
  m_prev_error = 0;
  m_have_prev = false;
}
