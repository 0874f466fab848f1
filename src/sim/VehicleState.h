// The kinematic state uSimMarineV22 propagates: local position (m), compass heading (deg),
// speed through the water (m/s) and depth (m, positive down).
#pragma once

#include <optional>
#include <string>

struct VehicleState {
  double x = 0;
  double y = 0;
  double heading = 0;
  double speed = 0;
  double depth = 0;
};

// Parses the start_pos / USM_RESET form "x=100, y=150, speed=0, heading=45, depth=0" on top
// of `base` (fields not given keep their value); nothing on an unknown field or bad number.
std::optional<VehicleState> parseVehiclePose(const std::string& spec, const VehicleState& base);
