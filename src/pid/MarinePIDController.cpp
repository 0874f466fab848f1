#include "MarinePIDController.h"

#include <algorithm>
#include <cmath>

#include "AngleUtils.h"

void MarinePIDController::setConfig(const MarinePIDConfig& c) {
  m_cfg = c;
  PIDGains yaw = c.yaw;
  yaw.output_limit = c.max_rudder;
  m_yaw_pid.setGains(yaw);
  PIDGains spd = c.speed;
  spd.output_limit = c.max_thrust;
  m_speed_pid.setGains(spd);
  PIDGains z = c.z_to_pitch;
  z.output_limit = degToRadians(c.max_pitch);
  m_z_pid.setGains(z);
  PIDGains p = c.pitch;
  p.output_limit = c.max_elevator;
  m_pitch_pid.setGains(p);
}

void MarinePIDController::setDesiredHeading(double deg, double t) {
  m_des_heading = angle360(deg);
  m_des_time = std::max(m_des_time, t);
}
void MarinePIDController::setDesiredSpeed(double mps, double t) {
  m_des_speed = mps;
  m_des_time = std::max(m_des_time, t);
}
void MarinePIDController::setDesiredDepth(double m, double t) {
  m_des_depth = m;
  m_des_time = std::max(m_des_time, t);
}
void MarinePIDController::setNavHeading(double deg, double t) {
  m_nav_heading = angle360(deg);
  m_nav_time = std::max(m_nav_time, t);
}
void MarinePIDController::setNavSpeed(double mps, double t) {
  m_nav_speed = mps;
  m_nav_time = std::max(m_nav_time, t);
}
void MarinePIDController::setNavDepth(double m, double t) {
  m_nav_depth = m;
  m_nav_time = std::max(m_nav_time, t);
}

void MarinePIDController::setHelmDriving(bool driving) {
  if (driving && !m_helm_driving) {
    // Old integrals and error history belong to a previous engagement.
    m_yaw_pid.reset();
    m_speed_pid.reset();
    m_z_pid.reset();
    m_pitch_pid.reset();
    m_last_step = -1;
  }
  m_helm_driving = driving;
}

const char* MarinePIDController::idleReason(double now) const {
  if (!m_helm_driving) return "helm not driving";
  if (!m_des_heading || !m_des_speed) return "no desired heading/speed yet";
  if (!m_nav_heading || !m_nav_speed) return "no navigation yet";
  if (m_cfg.helm_stale_time > 0 && now - m_des_time > m_cfg.helm_stale_time)
    return "helm input stale";
  if (m_cfg.nav_stale_time > 0 && now - m_nav_time > m_cfg.nav_stale_time) return "nav input stale";
  return "";
}

std::optional<ActuatorCommand> MarinePIDController::step(double now) {
  if (!commanding(now)) {
    m_last_step = -1;
    return std::nullopt;
  }
  const double dt = (m_last_step >= 0) ? now - m_last_step : 0;
  m_last_step = now;

  ActuatorCommand cmd;
  // Positive rudder turns to starboard (increasing heading), so the signed shortest turn
  // from the present to the desired heading is the error.
  cmd.rudder = m_yaw_pid.run(headingDelta(*m_nav_heading, *m_des_heading), dt);
  if (m_cfg.speed_factor != 0) {
    cmd.thrust = std::clamp(*m_des_speed * m_cfg.speed_factor, -m_cfg.max_thrust, m_cfg.max_thrust);
  } else {
    cmd.thrust = m_speed_pid.run(*m_des_speed - *m_nav_speed, dt);
  }
  if (m_cfg.depth_control && m_des_depth && m_nav_depth) {
    // As the original's: the depth loop asks for a pitch in radians (within maxpitch,
    // given in degrees), the pitch loop works in degrees. Positive = nose down = deeper;
    // NAV_PITCH is radians, positive nose up.
    const double want_pitch = m_z_pid.run(*m_des_depth - *m_nav_depth, dt);
    const double have_pitch = -m_nav_pitch_rad;
    cmd.elevator = m_pitch_pid.run(radToDegrees(want_pitch - have_pitch), dt);
  }
  return cmd;
}
