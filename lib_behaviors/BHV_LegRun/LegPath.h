// The course of BHV_LegRun: back and forth on the leg p1-p2, and at each end a turn around
// a circle of radius turn_rad just beyond it (a keyhole turn), so the vehicle comes back
// onto the same line for the next leg.
#pragma once

#include <vector>

#include "XYPoint.h"

// The points of the turn at `end` of the leg from `start`, in visiting order: on the circle
// of `radius` centred `radius` beyond `end` on the leg's line, every 45 degrees of it from
// `end` round to `end` again, to starboard (clockwise seen from above) or port. Empty for a
// radius of 0 (the vehicle just turns back at the end).
std::vector<XYPoint> keyholeTurn(const XYPoint& start, const XYPoint& end, double radius,
                                 bool starboard);

// How far along the leg start -> end the point (x, y) has come, as a fraction of the leg
// (below 0 before the start, above 1 past the end).
double legFraction(const XYPoint& start, const XYPoint& end, double x, double y);
