#include "ConstantValueBehavior.h"

#include <cmath>

#include "BuildUtils.h"
#include "MBUtils.h"
#include "ZAIC_PEAK.h"

ConstantValueBehavior::ConstantValueBehavior(IvPDomain domain, ConstantValueSpec spec)
    : IvPBehavior(domain), m_spec(std::move(spec)) {
  m_domain = subDomain(m_domain, m_spec.domain_var);
  // The guide makes duration mandatory for these behaviors: unset, they complete at once.
  IvPBehavior::setParam("duration", "0");
  addInfoVars(m_spec.nav_var);
}

bool ConstantValueBehavior::setParam(std::string param, std::string value) {
  param = tolower(stripBlankEnds(param));
  value = stripBlankEnds(value);
  if (param == m_spec.value_param) {
    double desired = 0;
    if (!setDoubleOnString(desired, value) || !std::isfinite(desired)) return false;
    m_desired = desired;
    return true;
  }
  if (param == "peakwidth") return setNonNegDoubleOnString(m_spec.peakwidth, value);
  if (param == "basewidth") return setNonNegDoubleOnString(m_spec.basewidth, value);
  if (param == "summitdelta") return setNonNegDoubleOnString(m_spec.summitdelta, value);
  if (param == m_spec.mismatch_param) return setNonWhiteVarOnString(m_mismatch_var, value);
  return false;
}

std::optional<double> ConstantValueBehavior::mismatch() const {
  bool ok = false;
  const double observed = getBufferDoubleVal(m_spec.nav_var, ok);
  if (!ok) return std::nullopt;
  double delta = m_desired - observed;
  if (m_spec.wrap) {
    delta = std::fmod(delta, 360.0);
    if (delta > 180) delta -= 360;
    if (delta <= -180) delta += 360;
  }
  return delta;
}

void ConstantValueBehavior::postMismatch() {
  if (m_mismatch_var.empty()) return;
  if (const auto delta = mismatch()) postMessage(m_mismatch_var, *delta);
}

void ConstantValueBehavior::onIdleState() {
  if (m_spec.mismatch_while_idle) postMismatch();
}

IvPFunction* ConstantValueBehavior::onRunState() {
  postMismatch();
  ZAIC_PEAK zaic(m_domain, m_spec.domain_var);
  zaic.setSummit(m_desired);
  zaic.setPeakWidth(m_spec.peakwidth);
  zaic.setBaseWidth(m_spec.basewidth);
  zaic.setSummitDelta(m_spec.summitdelta);
  zaic.setValueWrap(m_spec.wrap);
  IvPFunction* ipf = zaic.extractIvPFunction();
  if (!ipf) postWMessage("ZAIC problems: " + zaic.getWarnings());
  return ipf;
}
