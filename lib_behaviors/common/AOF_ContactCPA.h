// The objective of collision avoidance over course x speed (users guide 38.6, Fig. 105-106):
// each candidate (heading, speed), held for time_on_leg seconds against a contact holding
// its own, is rated by the range at their closest point of approach, through the utility
// ramp g(): minimum utility at or below min_util_cpa_dist, maximum at or above
// max_util_cpa_dist, linear in between.
#pragma once

#include <vector>

#include "AOF.h"
#include "CPAEngine.h"

// The CPA range to utility ramp g() of guide Fig. 106 (0 to 100).
struct CPAUtilityRamp {
  double min_util_cpa_dist = 10;
  double max_util_cpa_dist = 75;
  double utility(double cpa) const;
};

class AOF_ContactCPA : public AOF {
 public:
  // `domain` must hold "course" and "speed"; other variables are ignored.
  AOF_ContactCPA(IvPDomain domain, const CPAEngine& engine, CPAUtilityRamp ramp,
                 double time_on_leg);

  double evalPoint(std::vector<double> point) override;
  // The same by point indices of the course and speed variables, with the candidate's
  // velocity taken from tables made once: cheap enough to rate every point of a domain.
  virtual double evalIndex(int course_ix, int speed_ix) const;
  // Which flat part of the function a point lies in (0: certain collision, 1: all clear),
  // or -1 where the utility varies; a subclass adding terms says the same of its own.
  virtual int plateauClass(int course_ix, int speed_ix) const;
  // Point counts of the course and speed variables, and their positions in the domain.
  int courseCount() const { return m_course_count; }
  int speedCount() const { return m_speed_count; }
  int courseDim() const { return m_course_dim; }
  int speedDim() const { return m_speed_dim; }

  double cpaAt(int course_ix, int speed_ix) const;
  const CPAEngine& engine() const { return m_engine; }
  const CPAUtilityRamp& ramp() const { return m_ramp; }
  double timeOnLeg() const { return m_time_on_leg; }

 protected:
  double courseValue(int course_ix) const { return m_domain.getVal(m_course_dim, course_ix); }
  double speedValue(int speed_ix) const { return m_domain.getVal(m_speed_dim, speed_ix); }

 private:
  CPAEngine m_engine;
  CPAUtilityRamp m_ramp;
  double m_time_on_leg;
  int m_course_dim = -1, m_speed_dim = -1;
  int m_course_count = 0, m_speed_count = 0;
  std::vector<double> m_sin, m_cos, m_speeds;
};
