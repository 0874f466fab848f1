// Track-line following for BHV_Waypoint (guide §23.8).
#pragma once

#include "XYPoint.h"

// The point to steer at on the leg prev -> next: the foot of the perpendicular from ownship
// onto the leg, moved `lead` metres toward `next`, and never past it. Within `lead_damper`
// of the line the lead is stretched, up to 3x on the line, so the vehicle settles onto the
// line instead of overshooting it (lead_damper <= 0: no stretching).
XYPoint trackLinePoint(const XYPoint& prev, const XYPoint& next, double osx, double osy,
                       double lead, double lead_damper);
