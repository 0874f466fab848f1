#include "MarineSimModel.h"

#include <algorithm>
#include <cmath>

#include "AngleUtils.h"

namespace {
double clip(double v, double lo, double hi) { return std::clamp(v, lo, hi); }
}  // namespace

double MarineSimModel::nextSpeed(double dt, const Actuators& act) const {
  const double raw = m_thrust_map.getSpeedValue(clip(act.thrust, -100, 100));
  const double loss = std::fabs(clip(act.rudder, -100, 100)) / 100.0 * m_params.turn_loss;
  const double turned = raw * (1 - loss);
  const double prev = m_state.speed;
  const double accel = m_params.max_acceleration;
  const double decel = m_params.max_deceleration;
  if (accel > 0 && (turned - prev) / dt > accel) return prev + accel * dt;
  if (decel > 0 && (prev - turned) / dt > decel) return prev - decel * dt;
  return turned;
}

double MarineSimModel::nextHeading(double dt, const Actuators& act) const {
  const double thrust = clip(act.thrust, -100, 100);
  double delta = clip(act.rudder, -100, 100) * m_params.turn_rate / 100.0 * dt;
  // More turn above 50% thrust, less below, none at zero; reversed when going astern.
  delta *= 1 + (std::fabs(thrust) - 50) / 50;
  if (thrust < 0) delta = -delta;
  delta += m_params.rotate_speed * dt;
  return angle360(m_state.heading + delta);
}

void MarineSimModel::nextPosition(double dt, const VehicleState& prev, double speed, double heading,
                                  double& x, double& y) const {
  const double v = (speed + prev.speed) / 2;
  const double s = std::sin(degToRadians(prev.heading)) + std::sin(degToRadians(heading));
  const double c = std::cos(degToRadians(prev.heading)) + std::cos(degToRadians(heading));
  // Opposite headings have no mean; the new heading is then as good as any.
  const double theta = (s == 0 && c == 0) ? degToRadians(heading) : std::atan2(s, c);
  x = prev.x + std::sin(theta) * v * dt + m_params.drift_x * dt;
  y = prev.y + std::cos(theta) * v * dt + m_params.drift_y * dt;
}

double MarineSimModel::nextDepth(double dt, const VehicleState& prev, double speed,
                                 const Actuators& act) const {
  const double v = (speed + prev.speed) / 2;
  double ratio = (m_params.max_depth_rate_speed > 0) ? v / m_params.max_depth_rate_speed : 0;
  ratio = clip(ratio, -1, 1);
  const double elev = clip(act.elevator / 100.0, -1, 1);
  // The guide's equation adds buoyancy_rate, yet calls positive values "positively buoyant"
  // and "the rate at which the vehicle floats to the surface": it must reduce depth.
  const double rate = ratio * ratio * elev * m_params.max_depth_rate - m_params.buoyancy_rate;
  const double z = prev.depth + rate * dt;
  return (z < 0) ? 0 : z;
}

void MarineSimModel::propagate(double dt, const Actuators& act) {
  if (!(dt > 0) || !std::isfinite(dt)) return;
  const VehicleState prev = m_state;
  const double speed = nextSpeed(dt, act);
  m_state.speed = speed;  // the heading step reads nothing of speed, but keep the order
  const double heading = nextHeading(dt, act);
  double x = 0;
  double y = 0;
  nextPosition(dt, prev, speed, heading, x, y);
  const double depth = nextDepth(dt, prev, speed, act);
  m_state = {x, y, heading, speed, depth};
}

double MarineSimModel::headingOverGround() const {
  const double vx = std::sin(degToRadians(m_state.heading)) * m_state.speed + m_params.drift_x;
  const double vy = std::cos(degToRadians(m_state.heading)) * m_state.speed + m_params.drift_y;
  if (vx == 0 && vy == 0) return m_state.heading;
  return relAng(0, 0, vx, vy);
}

double MarineSimModel::speedOverGround() const {
  const double vx = std::sin(degToRadians(m_state.heading)) * m_state.speed + m_params.drift_x;
  const double vy = std::cos(degToRadians(m_state.heading)) * m_state.speed + m_params.drift_y;
  return std::hypot(vx, vy);
}
