// The last step of the transit behaviors (Waypoint, Loiter, StationKeep, ...): one
// course x speed IvP function from a course ZAIC and a speed ZAIC.
#pragma once

#include <string>

#include "IvPFunction.h"
#include "ZAIC_PEAK.h"

// Couples the two ZAICs' functions with weights crs_pct and 100-crs_pct. If either cannot
// be built, nothing leaks: the result is nullptr and `warnings` holds the ZAICs' reasons.
IvPFunction* coupleCourseSpeed(ZAIC_PEAK& crs, ZAIC_PEAK& spd, double crs_pct,
                               std::string& warnings);

// The peaks Loiter and Waypoint ask for: speed at `speed` (summit width speed/2, base
// 1.6, summit delta 20), and course at `course` (base 180, summit delta 50, wrapping).
void setCruiseSpeedPeak(ZAIC_PEAK& spd, double speed);
void setTransitCoursePeak(ZAIC_PEAK& crs, double course);
