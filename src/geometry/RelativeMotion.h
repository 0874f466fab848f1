// How one moving point sees another (ownship and a contact, two vehicles of a fleet): range
// rate, bearing rate and relative bearings, in the compass convention of AngleUtils.h.
#pragma once

#include "MotionState.h"

double rangeBetween(const MotionState& a, const MotionState& b);
// d/dt of the range from a to b (m/s): negative while they close.
double rangeRate(const MotionState& a, const MotionState& b);
// d/dt of the compass bearing from a to b (degrees/s, positive = clockwise); 0 when they
// coincide.
double bearingRate(const MotionState& a, const MotionState& b);
// Bearing of (x,y) as seen from `from`, relative to its heading, in [0,360): 0 dead ahead,
// 90 abeam to starboard, 270 abeam to port.
double relativeBearing(const MotionState& from, double x, double y);
// The speed of `mover` towards the point (x,y) (m/s; negative when moving away).
double speedTowards(const MotionState& mover, double x, double y);
// Where `m` is `seconds` later.
MotionState advanced(const MotionState& m, double seconds);
