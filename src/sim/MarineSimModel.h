// The vehicle model of uSimMarineV22 and uSimMarine (users guide 54.5), as the original's
// logs show it behaving (docs/vehicle-sim.md): each step updates speed, heading, position
// and depth, in that order, from the actuators and the elapsed time. No MOOS here, so it is
// tested directly.
#pragma once

#include "ThrustMap.h"
#include "VehicleState.h"

// The two simulators differ in how the rudder turns the vehicle: uSimMarine (Legacy) as
// the guide's formula says, uSimMarineV22 also in proportion to the speed.
enum class SimGeneration { Legacy, V22 };

struct MarineSimParams {
  SimGeneration generation = SimGeneration::V22;
  double turn_rate = 70;              // [0,100]
  double turn_loss = 0.85;            // [0,1] speed lost at full rudder
  double max_acceleration = 0;        // m/s^2; 0 = unlimited (the original's default)
  double max_deceleration = 0.5;      // m/s^2; 0 = unlimited
  double max_depth_rate = 0.5;        // m/s
  double max_depth_rate_speed = 2.0;  // m/s
  double buoyancy_rate = 0.025;       // m/s towards the surface
  double rotate_speed = 0;            // deg/s external rotation
  double drift_x = 0;                 // m/s
  double drift_y = 0;                 // m/s
};

struct Actuators {
  double thrust = 0;    // [-100,100]
  double rudder = 0;    // [-100,100]
  double elevator = 0;  // [-100,100]
};

class MarineSimModel {
 public:
  void setParams(const MarineSimParams& p) { m_params = p; }
  MarineSimParams& params() { return m_params; }
  const MarineSimParams& params() const { return m_params; }
  void setThrustMap(const ThrustMap& m) { m_thrust_map = m; }
  const ThrustMap& thrustMap() const { return m_thrust_map; }

  void setState(const VehicleState& s) { m_state = s; }
  const VehicleState& state() const { return m_state; }

  // Advances by dt seconds (ignored unless 0 < dt and finite).
  void propagate(double dt, const Actuators& act);

  // The individual steps, exposed so each can be checked on its own.
  // The speed the actuators drive the vehicle at over the step: the thrust map, less the
  // turn loss, within the acceleration limits from the present speed.
  double drivenSpeed(double dt, const Actuators& act) const;
  // The speed after the step (posted, and used for the position): the mean of the present
  // and the driven speed (the guide's eq. 8 mean, which the original carries forward).
  double nextSpeed(double dt, const Actuators& act) const;
  double nextHeading(double dt, const Actuators& act) const;
  // Position after a step at mean `speed`, the heading going from prev.heading to
  // `heading`.
  void nextPosition(double dt, const VehicleState& prev, double speed, double heading, double& x,
                    double& y) const;
  // Depth, sinking speed and pitch after a step at the driven speed `driven`.
  void nextDepth(double dt, const VehicleState& prev, double driven, const Actuators& act,
                 VehicleState& next) const;

  // Velocity over ground (water speed plus drift) as compass heading and speed.
  double headingOverGround() const;
  double speedOverGround() const;

 private:
  MarineSimParams m_params;
  ThrustMap m_thrust_map;
  VehicleState m_state;
};
