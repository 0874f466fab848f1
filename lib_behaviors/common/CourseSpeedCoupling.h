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

// The peaks Waypoint asks for: speed at `speed` (summit width speed/2, base 1.6, summit
// delta 20), and course at `course` (base 180, summit delta 50, wrapping).
void setCruiseSpeedPeak(ZAIC_PEAK& spd, double speed);
void setTransitCoursePeak(ZAIC_PEAK& crs, double course);

// The original's Loiter function (its BHV_IPF in the Charlie log): course falling evenly
// from `course` to 0 at the opposite heading, and speed all or nothing, every grid speed
// less than one grid step (`speed_step`) from `speed` at the top. Coupled 50/50, the two
// grid speeds around an off-grid speed tie and the lower one is chosen, as the original's
// (Charlie: speed 1.3 on a 0.2 m/s grid, DESIRED_SPEED 1.2 throughout).
void setLoiterSpeedPeak(ZAIC_PEAK& spd, double speed, double speed_step);
void setLoiterCoursePeak(ZAIC_PEAK& crs, double course);
