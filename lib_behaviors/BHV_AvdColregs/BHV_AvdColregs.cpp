#include "BHV_AvdColregs.h"

#include <cmath>

#include "BuildUtils.h"
#include "ColregsObjective.h"
#include "CourseSpeedCoupling.h"
#include "MBUtils.h"
#include "ZAIC_PEAK.h"

BHV_AvdColregs::BHV_AvdColregs(IvPDomain domain, const std::string& type_name)
    : IvPContactBehavior(subDomain(domain, "course,speed")), m_v22(strEnds(type_name, "V22")) {}

bool BHV_AvdColregs::setParam(std::string param, std::string value) {
  if (IvPContactBehavior::setParam(param, value)) return true;
  param = tolower(stripBlankEnds(param));
  value = stripBlankEnds(value);
  if (param == "completed_dist") return setPosDoubleOnString(m_completed_dist, value);
  if (param == "max_util_cpa_dist") return setNonNegDoubleOnString(m_ramp.max_util_cpa_dist, value);
  if (param == "min_util_cpa_dist") return setNonNegDoubleOnString(m_ramp.min_util_cpa_dist, value);
  if (param == "pwt_inner_dist") return setNonNegDoubleOnString(m_pwt_inner, value);
  if (param == "pwt_outer_dist") return setNonNegDoubleOnString(m_pwt_outer, value);
  if (param == "pwt_grade") return parseGrade(value, m_grade);
  if (param == "no_alert_request") return setBooleanOnString(m_no_alert_request, value);
  // The guide's name, and the spelling the original's m34 mission uses.
  if (param == "giveaway_bow_dist" || param == "giveway_bow_dist")
    return setNonNegDoubleOnString(m_giveaway_bow_dist, value);
  if (param == "refinery" || param == "use_refinery")
    return setBooleanOnString(m_build.use_refinery, value);
  if (param == "post_per_contact_info") return setBooleanOnString(m_post_per_contact_info, value);
  return false;
}

void BHV_AvdColregs::onSetParamComplete() {
  IvPContactBehavior::onSetParamComplete();
  if (m_ramp.max_util_cpa_dist < m_ramp.min_util_cpa_dist)
    m_ramp.max_util_cpa_dist = m_ramp.min_util_cpa_dist;
  if (m_pwt_outer < m_pwt_inner) m_pwt_outer = m_pwt_inner;
}

void BHV_AvdColregs::onHelmStart() {
  if (!m_no_alert_request) postAlertRequest(m_pwt_outer, m_completed_dist);
}

std::string BHV_AvdColregs::perContact(const std::string& var) const {
  return m_post_per_contact_info ? var + "_" + toupper(m_contact) : var;
}

IvPFunction* BHV_AvdColregs::onRunState() {
  if (!updatePlatformInfo()) return nullptr;
  const double range = m_rel.range;
  if (beyondCompletedDist(range, m_completed_dist)) {
    m_state = ColregsState{ColregsMode::Complete, "none"};
    postMode(0);
    setComplete();
    return nullptr;
  }
  const double fraction = gradedPriority(range, m_pwt_inner, m_pwt_outer, m_grade);
  applyPriorityFraction(fraction);
  if (fraction <= 0) {
    // Out of reach: no mode until the contact comes within pwt_outer_dist.
    m_state = ColregsState{};
  } else {
    // The stand-on vessel acts when the give-way one has left it too close (rule 17(b)).
    const bool in_extremis =
        range <= m_pwt_inner &&
        CPAEngine(m_os, m_cn).cpaOnPresentLeg(m_time_on_leg) < m_ramp.min_util_cpa_dist;
    m_state = nextColregsState(m_state, m_rel, in_extremis);
  }
  postMode(fraction);
  postBearingLine(fraction);
  postRunXFlags();
  if (fraction <= 0) return nullptr;
  return buildFunction();
}

void BHV_AvdColregs::onIdleState() {
  IvPContactBehavior::onIdleState();
  m_state = ColregsState{};
}

IvPFunction* BHV_AvdColregs::buildFunction() {
  if (m_state.mode == ColregsMode::StandOn) return standOnFunction();
  ColregsObjective aof(m_domain, CPAEngine(m_os, m_cn), m_ramp, m_time_on_leg, m_state.mode,
                       m_giveaway_bow_dist);
  std::string warnings;
  IvPFunction* ipf = buildCPAFunction(aof, m_build, warnings);
  if (!ipf) postWMessage("Unable to build the COLREGS function: " + warnings);
  return ipf;
}

IvPFunction* BHV_AvdColregs::standOnFunction() {
  // Hold the present course and speed: narrow peaks on both, coupled evenly.
  ZAIC_PEAK crs(subDomain(m_domain, "course"), "course");
  crs.setSummit(m_os.heading);
  crs.setPeakWidth(5);
  crs.setBaseWidth(60);
  crs.setSummitDelta(20);
  crs.setValueWrap(true);
  ZAIC_PEAK spd(subDomain(m_domain, "speed"), "speed");
  spd.setSummit(m_os.speed);
  spd.setPeakWidth(0.2);
  spd.setBaseWidth(1.0);
  spd.setSummitDelta(20);
  std::string warnings;
  IvPFunction* ipf = coupleCourseSpeed(crs, spd, 50, warnings);
  if (!ipf) postWMessage("Unable to build the stand-on function: " + warnings);
  return ipf;
}

void BHV_AvdColregs::postMode(double fraction) {
  const std::string mode =
      m_state.submode == "none" ? m_state.modeName() : m_state.modeName() + ":" + m_state.submode;
  postMessage(perContact("RANGE_AVD"), std::round(m_rel.range * 100) / 100);
  postMessage(perContact("CLOSING_SPD_AVD"), std::round(m_rel.roc * 100) / 100);
  if (mode != m_last_mode_posted) {
    m_last_mode_posted = mode;
    postMessage(perContact("COLREGS_AVOID_MODE"), mode);
    if (m_post_per_contact_info)
      postMessage(perContact("COLREGS_SUMMARY"), "mode=" + m_state.fullName());
    if (m_v22) postMessage(perContact("COL22_AVOID_MODE"), m_state.modeName());
  }
  if (!m_post_per_contact_info) return;
  postMessage(perContact("AVDCOL_RANGE"), std::round(m_rel.range * 100000) / 100000);
  postMessage(perContact("COLREGS_AVOID_PWT"), std::round(appliedPriority() * 100000) / 100000);
  postMessage(perContact("COLREGS_AVOID_IX"), m_state.modeId());
  postMessage(perContact("COLREGS_CONTACT_HDG"), std::round(m_cn.heading * 100) / 100);
  if (m_v22) postMessage(perContact("COL22_RELEVANCE"), std::round(fraction * 100000) / 100000);
}

std::string BHV_AvdColregs::expandMacros(std::string text) const {
  text = findReplace(text, "$[FULL_MODE]", m_state.fullName());
  text = findReplace(text, "$[MODE_ID]", intToString(m_state.modeId()));
  return IvPContactBehavior::expandMacros(text);
}
