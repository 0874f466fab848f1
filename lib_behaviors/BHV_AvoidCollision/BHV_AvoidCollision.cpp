// Avoids collisions and near collisions with one contact (users guide ch. 38): every
// course x speed candidate is rated by its CPA with the contact through the utility ramp
// of 38.6 (AOF_ContactCPA, built with the Reflector, optionally through the CPA refinery),
// weighed by a priority that grows as the range closes (38.5). Spawned per contact from the
// contact manager's alerts, for which it asks at helm start-up (38.4).
#include <algorithm>
#include <cmath>

#include "AOF_ContactCPA.h"
#include "BuildUtils.h"
#include "CPARefinery.h"
#include "IvPContactBehavior.h"
#include "MBUtils.h"

namespace {

class BHV_AvoidCollision : public IvPContactBehavior {
 public:
  explicit BHV_AvoidCollision(IvPDomain domain)
      : IvPContactBehavior(subDomain(domain, "course,speed")) {}

  bool setParam(std::string param, std::string value) override {
    if (IvPContactBehavior::setParam(param, value)) return true;
    param = tolower(stripBlankEnds(param));
    value = stripBlankEnds(value);
    if (param == "completed_dist") return setPosDoubleOnString(m_completed_dist, value);
    if (param == "max_util_cpa_dist")
      return setNonNegDoubleOnString(m_ramp.max_util_cpa_dist, value);
    if (param == "min_util_cpa_dist")
      return setNonNegDoubleOnString(m_ramp.min_util_cpa_dist, value);
    if (param == "pwt_inner_dist") return setNonNegDoubleOnString(m_pwt_inner, value);
    if (param == "pwt_outer_dist") return setNonNegDoubleOnString(m_pwt_outer, value);
    if (param == "pwt_grade") return parseGrade(value, m_grade);
    if (param == "no_alert_request") return setBooleanOnString(m_no_alert_request, value);
    if (param == "use_refinery") return setBooleanOnString(m_build.use_refinery, value);
    return false;
  }

  void onSetParamComplete() override {
    IvPContactBehavior::onSetParamComplete();
    // A ramp upside down would rate collisions best.
    if (m_ramp.max_util_cpa_dist < m_ramp.min_util_cpa_dist)
      m_ramp.max_util_cpa_dist = m_ramp.min_util_cpa_dist;
    if (m_pwt_outer < m_pwt_inner) m_pwt_outer = m_pwt_inner;
  }

  void onHelmStart() override {
    if (!m_no_alert_request) postAlertRequest(m_pwt_outer, m_completed_dist);
  }

  IvPFunction* onRunState() override {
    if (!updatePlatformInfo()) return nullptr;
    const double range = m_rel.range;
    const std::string suffix = "_" + toupper(m_contact);
    postMessage("RANGE_AVD" + suffix, std::round(range * 100) / 100);
    postMessage("CLOSING_SPD_AVD" + suffix, std::round(m_rel.roc * 100) / 100);
    if (beyondCompletedDist(range, m_completed_dist)) {
      setComplete();
      return nullptr;
    }
    const double fraction = gradedPriority(range, m_pwt_inner, m_pwt_outer, m_grade);
    applyPriorityFraction(fraction);
    postBearingLine(fraction);
    postRunXFlags();
    if (fraction <= 0) return nullptr;
    AOF_ContactCPA aof(m_domain, CPAEngine(m_os, m_cn), m_ramp, m_time_on_leg);
    CPABuildOptions build = m_build;
    // Distant contacts weigh little: fewer pieces for them.
    build.max_pieces = static_cast<int>(build.max_pieces * (0.4 + 0.6 * fraction));
    std::string warnings;
    IvPFunction* ipf = buildCPAFunction(aof, build, warnings);
    if (!ipf) postWMessage("Unable to build the CPA function: " + warnings);
    return ipf;
  }

 private:
  double m_completed_dist = 500;
  CPAUtilityRamp m_ramp;  // 10 and 75 m
  double m_pwt_inner = 50;
  double m_pwt_outer = 200;
  PriorityGrade m_grade = PriorityGrade::Quasi;
  bool m_no_alert_request = false;
  CPABuildOptions m_build{false};
};

}  // namespace

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_AvoidCollision(domain);
}
