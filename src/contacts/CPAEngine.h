// The closest point of approach between ownship on a candidate leg (a heading and a speed
// held for `time_on_leg` seconds) and a contact holding its heading and speed (users guide
// 15.4, 38.6, Fig. 105). Built once per iteration from the two present states, after which
// rating a candidate costs a few multiplications, so a behavior can rate every point of a
// course x speed domain.
#pragma once

#include "MotionState.h"

class CPAEngine {
 public:
  CPAEngine(const MotionState& ownship, const MotionState& contact);

  // The least range between the two over [0, time_on_leg] if ownship takes heading `osh`
  // at speed `osv` now (time_on_leg < 0: no limit).
  double evalCPA(double osh, double osv, double time_on_leg) const;
  // The same with the candidate's velocity given as its east and north components.
  double evalCPAByVelocity(double os_vx, double os_vy, double time_on_leg) const;
  // Seconds from now until that closest approach.
  double evalTimeCPA(double osh, double osv, double time_on_leg) const;

  // Whether, on the candidate leg, ownship crosses the line ahead of the contact's bow
  // within time_on_leg, and if so how far ahead of the contact (m) it crosses.
  bool crossesBow(double osh, double osv, double time_on_leg, double& range_ahead) const;
  bool crossesBowByVelocity(double os_vx, double os_vy, double time_on_leg,
                            double& range_ahead) const;
  // Whether ownship crosses the contact's stern line (behind it) on the candidate leg.
  bool crossesStern(double osh, double osv, double time_on_leg) const;
  // Where the contact is at the closest approach, across the candidate's heading: metres
  // to starboard (positive) or to port (negative) of ownship. `sin_h`, `cos_h` are of the
  // candidate heading, (os_vx, os_vy) its velocity.
  double lateralAtCPA(double sin_h, double cos_h, double os_vx, double os_vy,
                      double time_on_leg) const;

  // The range now, and on ownship's present heading and speed.
  double range() const { return m_range; }
  double cpaOnPresentLeg(double time_on_leg) const;

  const MotionState& ownship() const { return m_os; }
  const MotionState& contact() const { return m_cn; }

 private:
  // When the closest approach comes for relative velocity (wx, wy) of the contact.
  double timeOfCPA(double wx, double wy, double time_on_leg) const;
  // Crossing of the contact's centre line ahead (sign +1) or astern (-1).
  bool crossesLine(double os_vx, double os_vy, double time_on_leg, int ahead, double& along) const;

  MotionState m_os, m_cn;
  double m_px, m_py;  // contact minus ownship
  double m_cvx, m_cvy;
  double m_range;
};
