// A point moving on a straight line: ownship, a contact, a vehicle of a fleet.
#pragma once

struct MotionState {
  double x = 0;        // m
  double y = 0;        // m
  double heading = 0;  // compass degrees (AngleUtils.h)
  double speed = 0;    // m/s
};
