// The kinematic state uSimMarineV22 propagates: local position (m), compass heading (deg),
// speed through the water (m/s), depth (m, positive down), and the vertical motion the
// elevator drives: the sinking speed (m/s, positive down) and the pitch it makes with the
// forward speed (rad, positive nose up, as NAV_PITCH).
#pragma once

#include <optional>
#include <string>

struct VehicleState {
  double x = 0;
  double y = 0;
  double heading = 0;
  double speed = 0;
  double depth = 0;
  double sink_rate = 0;
  double pitch = 0;
};

// Parses the start_pos / USM_RESET form "x=100, y=150, speed=0, heading=45, depth=0" on top
// of `base` (fields not given keep their value); nothing on an unknown field or bad number.
std::optional<VehicleState> parseVehiclePose(const std::string& spec, const VehicleState& base);
