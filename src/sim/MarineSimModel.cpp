#include "MarineSimModel.h"

#include <algorithm>
#include <cmath>

#include "AngleUtils.h"

namespace {
double clip(double v, double lo, double hi) { return std::clamp(v, lo, hi); }
}  // namespace

double MarineSimModel::drivenSpeed(double dt, const Actuators& act) const {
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

double MarineSimModel::nextSpeed(double dt, const Actuators& act) const {
  // The original averages with the previous speed and keeps the average, so the speed
  // closes half the gap to the driven speed each iteration (both sims' logs).
  return (m_state.speed + drivenSpeed(dt, act)) / 2;
}

double MarineSimModel::nextHeading(double dt, const Actuators& act) const {
  const double thrust = clip(act.thrust, -100, 100);
  double delta = clip(act.rudder, -100, 100) * m_params.turn_rate / 100.0 * dt;
  // More turn above 50% thrust, less below, none at zero; reversed when going astern.
  delta *= 1 + (std::fabs(thrust) - 50) / 50;
  if (m_params.generation == SimGeneration::V22) {
    // uSimMarineV22 also turns in proportion to the speed driven, a full turn rate at the
    // thrust map's top speed (fitted to its Alpha and Berta logs: 0.2 of the guide's rate
    // at 1 m/s with the 100:5 map).
    const double top = m_thrust_map.getSpeedValue(100);
    if (top > 0) delta *= std::fabs(drivenSpeed(dt, act)) / top;
  }
  if (thrust < 0) delta = -delta;
  delta += m_params.rotate_speed * dt;
  return angle360(m_state.heading + delta);
}

void MarineSimModel::nextPosition(double dt, const VehicleState& prev, double speed, double heading,
                                  double& x, double& y) const {
  const double s = std::sin(degToRadians(prev.heading)) + std::sin(degToRadians(heading));
  const double c = std::cos(degToRadians(prev.heading)) + std::cos(degToRadians(heading));
  // Opposite headings have no mean; the new heading is then as good as any.
  const double theta = (s == 0 && c == 0) ? degToRadians(heading) : std::atan2(s, c);
  x = prev.x + std::sin(theta) * speed * dt + m_params.drift_x * dt;
  y = prev.y + std::cos(theta) * speed * dt + m_params.drift_y * dt;
}

void MarineSimModel::nextDepth(double dt, const VehicleState& prev, double driven,
                               const Actuators& act, VehicleState& next) const {
  // The elevator accelerates the vehicle's sinking, the more the faster it goes; the pitch
  // is the angle of that sinking against the forward speed. The form and its constant are
  // fitted to the original's Delta log (docs/vehicle-sim.md); at full speed ratio,
  // max_depth_rate 5 and elevator 13 the sinking speed grows 6.5 m/s per second.
  const double ratio = m_params.max_depth_rate_speed > 0
                           ? clip(std::fabs(driven) / m_params.max_depth_rate_speed, 0, 1)
                           : 0;
  const double elev = clip(act.elevator / 100.0, -1, 1);
  double sink = prev.sink_rate + 10 * m_params.max_depth_rate * std::sqrt(ratio) * elev * dt;
  const double speed = std::fabs(driven);
  // Buoyancy is "the rate at which the vehicle floats to the surface": it reduces depth,
  // whatever sign the guide's eq. 11 gives it.
  double depth = prev.depth + (sink - m_params.buoyancy_rate) * dt;
  next.pitch = 0;
  if (std::fabs(sink) <= speed && speed > 0) {
    next.pitch = -std::asin(sink / speed);
  } else {
    // Sinking faster than the vehicle moves has no pitch: the original posts 0 and starts
    // over (its log at the end of Delta, stopping with the elevator down).
    sink = 0;
  }
  if (depth <= 0) {
    depth = 0;
    sink = std::max(sink, 0.0);  // the surface stops a rise
    if (sink == 0) next.pitch = 0;
  }
  next.depth = depth;
  next.sink_rate = sink;
}

void MarineSimModel::propagate(double dt, const Actuators& act) {
  if (!(dt > 0) || !std::isfinite(dt)) return;
  const VehicleState prev = m_state;
  const double driven = drivenSpeed(dt, act);
  const double heading = nextHeading(dt, act);
  const double speed = nextSpeed(dt, act);
  VehicleState next = prev;
  nextPosition(dt, prev, speed, heading, next.x, next.y);
  nextDepth(dt, prev, driven, act, next);
  next.heading = heading;
  next.speed = speed;
  m_state = next;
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
