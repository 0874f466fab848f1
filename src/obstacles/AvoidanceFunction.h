// The AvoidObstacle behavior's objective function (users guide 24.5): every course x speed
// candidate is rated by its closest point of approach (CPA) to one convex obstacle over the
// stretch it would sail within allowable_ttc seconds (speed x allowable_ttc metres). A CPA
// at or under min_util_cpa rates 0 (the inner buffer counts as the obstacle), at or over
// max_util_cpa 100, linearly in between. A candidate that would only come close after the
// allowable time is not penalized. Candidates slower than ownship is now are rated at
// ownship's speed, and none over less than min_path: slowing down does not clear an obstacle
// ahead, turning does (the original holds its speed and turns, its Bo-Alpha log shows).
//
// A vehicle cannot take a new course at once: with a turn radius the path of a candidate is
// the turn from ownship's heading onto the course (the shorter way, as the autopilot turns),
// then the straight run; a course whose turn sweeps through the obstacle rates low although
// its straight line is clear.
//
// The function is built piece by piece from exact values, not sampled by the Reflector:
// per course the CPA of the straight part is found from the obstacle's vertices (the
// distance from a point moving along a ray is convex, so its least value over the first L
// metres is at L or at the ray's closest approach), the turns to either side are sampled
// once per degree for all courses, the speed axis is cut into runs that a straight line
// fits within `tolerance`, and neighbouring courses with the same runs share pieces. A few
// hundred pieces result near an obstacle, one per course band elsewhere.
#pragma once

#include <memory>
#include <string>

#include "IvPDomain.h"
#include "IvPFunction.h"
#include "XYPolygon.h"

struct AvoidanceModel {
  double os_x = 0;
  double os_y = 0;
  XYPolygon obstacle;  // convex
  double min_util_cpa = 8;
  double max_util_cpa = 16;
  double allowable_ttc = 20;  // seconds
  double os_speed = 0;        // ownship's speed now (m/s)
  // The least stretch any candidate is rated over (m), however slow it and ownship are. A
  // vehicle turns on about the same radius at any speed, so crawling does not make a course
  // at the obstacle safer: rated over speed x allowable_ttc alone, a vehicle slowed to
  // 0.2 m/s found the course straight at it clear (1 m in 5 s) and crept in (Bo-Alpha).
  double min_path = 0;
  // With turn_radius > 0 a candidate's path first turns from os_heading onto its course,
  // the shorter way round, on this radius (m); then runs straight. 0: straight from ownship.
  double os_heading = 0;
  double turn_radius = 0;
};

// The exact utility (0..100) of holding `course` (degrees) at `speed` (m/s), the turn
// sampled twenty times finer than the built function does. Made once per model, asked for
// any number of candidates.
class AvoidanceUtility {
 public:
  explicit AvoidanceUtility(const AvoidanceModel& model);
  ~AvoidanceUtility();
  AvoidanceUtility(const AvoidanceUtility&) = delete;
  AvoidanceUtility& operator=(const AvoidanceUtility&) = delete;
  double operator()(double course, double speed) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};
double avoidanceUtility(const AvoidanceModel& model, double course, double speed);

struct AvoidanceBuild {
  IvPFunction* function = nullptr;  // caller owns it; null when flat or on error
  bool flat = false;                // every candidate rates the same: nothing to say
  double level = 100;               // when flat, what they rate (0: none keeps off the buffer)
  std::string error;                // domain without course and speed, bad polygon...
};

// Over `domain`, which must be exactly course and speed (in either order).
AvoidanceBuild buildAvoidanceFunction(const IvPDomain& domain, const AvoidanceModel& model,
                                      double tolerance = 0.5);
