// The controller of pMarinePIDV22: turns the helm's DESIRED_HEADING/SPEED/DEPTH and the
// navigation state into DESIRED_RUDDER/THRUST/ELEVATOR. Pure logic with explicit times
// (MOOS seconds), so it is tested without MOOS.
#pragma once

#include <optional>

#include "ScalarPID.h"

struct MarinePIDConfig {
  PIDGains yaw;         // heading error (deg) -> rudder
  PIDGains speed;       // speed error (m/s) -> thrust
  PIDGains z_to_pitch;  // depth error (m) -> pitch (rad, positive = nose down)
  PIDGains pitch;       // pitch error (deg) -> elevator
  double max_rudder = 100;
  double max_thrust = 100;
  double max_pitch = 15;  // deg (the depth loop's output, in radians, stays within it)
  double max_elevator = 13;
  double speed_factor = 0;  // non-zero: thrust = desired speed * speed_factor, no speed PID
  bool depth_control = true;
  // MOOS seconds without helm (DESIRED_*) or nav (NAV_*) updates before commanding stops;
  // 0 disables the check.
  double helm_stale_time = 10;
  double nav_stale_time = 10;
};

struct ActuatorCommand {
  double rudder = 0;
  double thrust = 0;
  std::optional<double> elevator;  // only with depth control
};

class MarinePIDController {
 public:
  void setConfig(const MarinePIDConfig& c);
  const MarinePIDConfig& config() const { return m_cfg; }

  // Inputs, each stamped with the MOOS time it arrived.
  void setDesiredHeading(double deg, double t);
  void setDesiredSpeed(double mps, double t);
  void setDesiredDepth(double m, double t);
  void setNavHeading(double deg, double t);
  void setNavSpeed(double mps, double t);
  void setNavDepth(double m, double t);
  void setNavPitch(double rad) { m_nav_pitch_rad = rad; }
  // The helm is in DRIVE (false when parked, manually overridden or disabled).
  void setHelmDriving(bool driving);

  // Why the controller is not commanding, or "" while it is.
  const char* idleReason(double now) const;
  bool commanding(double now) const { return idleReason(now)[0] == '\0'; }
  // The actuator values for this iteration, or nothing while not commanding.
  std::optional<ActuatorCommand> step(double now);

 private:
  MarinePIDConfig m_cfg;
  ScalarPID m_yaw_pid, m_speed_pid, m_z_pid, m_pitch_pid;

  std::optional<double> m_des_heading, m_des_speed, m_des_depth;
  double m_des_time = -1;  // latest of the helm's desired postings
  std::optional<double> m_nav_heading, m_nav_speed, m_nav_depth;
  double m_nav_time = -1;
  double m_nav_pitch_rad = 0;
  bool m_helm_driving = true;
  double m_last_step = -1;
};
