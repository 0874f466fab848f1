// The station-keep speed ramp (guide §35.4): zero at or inside the inner radius, rising
// linearly to outer_speed at the outer radius, transit_speed beyond it.
#pragma once

struct StationKeepSpeed {
  double inner_radius = 4;
  double outer_radius = 15;
  double outer_speed = 1.2;
  double transit_speed = 2.5;

  // The guide's reconciliation of inconsistent settings, which are not errors: an inner
  // radius beyond the outer one collapses both to the inner value, and a transit speed
  // below the outer speed is raised to it.
  void reconcile();
  // Preferred speed at `range` from the station point, with the settings as reconciled.
  double desiredSpeed(double range) const;
};
