#include "AOF_ContactCPA.h"

#include <cmath>

#include "AngleUtils.h"

double CPAUtilityRamp::utility(double cpa) const {
  if (cpa <= min_util_cpa_dist) return 0;
  if (cpa >= max_util_cpa_dist) return 100;
  return 100 * (cpa - min_util_cpa_dist) / (max_util_cpa_dist - min_util_cpa_dist);
}

AOF_ContactCPA::AOF_ContactCPA(IvPDomain domain, const CPAEngine& engine, CPAUtilityRamp ramp,
                               double time_on_leg)
    : AOF(domain), m_engine(engine), m_ramp(ramp), m_time_on_leg(time_on_leg) {
  m_course_dim = m_domain.getIndex("course");
  m_speed_dim = m_domain.getIndex("speed");
  if (m_course_dim < 0 || m_speed_dim < 0) return;
  m_course_count = static_cast<int>(m_domain.getVarPoints(m_course_dim));
  m_speed_count = static_cast<int>(m_domain.getVarPoints(m_speed_dim));
  for (int i = 0; i < m_course_count; ++i) {
    const double rad = degToRadians(courseValue(i));
    m_sin.push_back(std::sin(rad));
    m_cos.push_back(std::cos(rad));
  }
  for (int i = 0; i < m_speed_count; ++i) m_speeds.push_back(speedValue(i));
}

double AOF_ContactCPA::cpaAt(int course_ix, int speed_ix) const {
  const double v = m_speeds[speed_ix];
  return m_engine.evalCPAByVelocity(m_sin[course_ix] * v, m_cos[course_ix] * v, m_time_on_leg);
}

double AOF_ContactCPA::evalIndex(int course_ix, int speed_ix) const {
  return m_ramp.utility(cpaAt(course_ix, speed_ix));
}

int AOF_ContactCPA::plateauClass(int course_ix, int speed_ix) const {
  const double cpa = cpaAt(course_ix, speed_ix);
  if (cpa <= m_ramp.min_util_cpa_dist) return 0;
  if (cpa >= m_ramp.max_util_cpa_dist) return 1;
  return -1;
}

double AOF_ContactCPA::evalPoint(std::vector<double> point) {
  if (m_course_dim < 0 || m_speed_dim < 0) return 0;
  const int ci = m_domain.getDiscreteVal(m_course_dim, point[m_course_dim], 1);
  const int si = m_domain.getDiscreteVal(m_speed_dim, point[m_speed_dim], 1);
  return evalIndex(ci, si);
}
