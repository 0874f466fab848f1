#include "IvPContactBehavior.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "MBUtils.h"
#include "XYSegList.h"

namespace {

std::string num(double v, int precision) { return doubleToStringX(v, precision); }
std::string flag(bool v) { return v ? "true" : "false"; }

}  // namespace

IvPContactBehavior::IvPContactBehavior(IvPDomain domain) : IvPBehavior(std::move(domain)) {
  addInfoVars("NAV_X, NAV_Y, NAV_HEADING, NAV_SPEED, NODE_REPORT");
}

bool IvPContactBehavior::setParam(std::string param, std::string value) {
  param = tolower(stripBlankEnds(param));
  value = stripBlankEnds(value);
  return applyContactParam(param, value);
}

bool IvPContactBehavior::applyContactParam(const std::string& param, const std::string& value) {
  if (param == "contact") {
    if (value.empty() || strContainsWhite(value)) return false;
    m_contact = value;
    m_tracker.setName(value);
    return true;
  }
  if (param == "decay") return m_decay.set(value);
  if (param == "extrapolate") return setBooleanOnString(m_extrapolate, value);
  if (param == "on_no_contact_ok") return setBooleanOnString(m_on_no_contact_ok, value);
  if (param == "time_on_leg") return setPosDoubleOnString(m_time_on_leg, value);
  if (param == "bearing_lines" || param == "bearing_line_config") {
    if (isBoolean(value)) return setBooleanOnString(m_bearing_lines, value);
    // A color ramp "white:0, green:0.65, yellow:0.8, red:1.0": each color from that
    // relevance up.
    std::vector<std::pair<std::string, double>> ramp;
    for (const auto& part : parseString(value, ',')) {
      std::string thresh = stripBlankEnds(part);
      const std::string color = stripBlankEnds(biteStringX(thresh, ':'));
      double t = 0;
      if (color.empty() || !setDoubleOnString(t, thresh)) return false;
      ramp.emplace_back(color, t);
    }
    if (ramp.empty()) return false;
    std::sort(ramp.begin(), ramp.end(), [](auto& a, auto& b) { return a.second < b.second; });
    m_bearing_ramp = ramp;
    m_bearing_lines = true;
    return true;
  }
  if (ExclusionFilter::isFilterParam(param)) return m_filter.setParam(param, value);
  if (param == "exit_on_filter_group") return setBooleanOnString(m_exit_on_filter_group, value);
  if (param == "exit_on_filter_vtype") return setBooleanOnString(m_exit_on_filter_vtype, value);
  if (param == "exit_on_filter_region") return setBooleanOnString(m_exit_on_filter_region, value);
  if (param == "cnflag") {
    auto f = ContactFlag::parse(value);
    if (!f) return false;
    m_cn_flags.push_back(*f);
    return true;
  }
  if (param == "runxflag" || param == "runx_flag" || param == "spawnxflag" ||
      param == "spawnx_flag") {
    auto f = MissionFlag::parse(value);
    if (!f) return false;
    (param.rfind("run", 0) == 0 ? m_runx_flags : m_spawnx_flags).push_back(*f);
    return true;
  }
  // Disabling by BHV_ABLE_FILTER is the helm's part (guide 49.8.1); the behavior allows it.
  if (param == "can_disable") {
    bool ignored = false;
    return setBooleanOnString(ignored, value);
  }
  return false;
}

bool IvPContactBehavior::updatePlatformInfo() {
  bool okx = false, oky = false, okh = false, okv = false;
  m_os.x = getBufferDoubleVal("NAV_X", okx);
  m_os.y = getBufferDoubleVal("NAV_Y", oky);
  m_os.heading = getBufferDoubleVal("NAV_HEADING", okh);
  m_os.speed = getBufferDoubleVal("NAV_SPEED", okv);
  if (!okx || !oky) {
    postWMessage("No ownship X/Y info in info_buffer.");
    return false;
  }
  if (!okh || !okv) {
    postWMessage("No ownship heading or speed info in info_buffer.");
    return false;
  }
  const double now = getBufferCurrTime();
  bool ok = false;
  for (const auto& report : getBufferStringVector("NODE_REPORT", ok)) m_tracker.offer(report, now);
  if (!m_tracker.known()) {
    // Just spawned: the latest report in the buffer may be this contact's.
    const std::string latest = getBufferStringVal("NODE_REPORT", ok);
    if (ok) m_tracker.offer(latest, now - std::max(0.0, getBufferTimeVal("NODE_REPORT")));
  }
  if (m_first_look < 0) m_first_look = now;
  if (!m_tracker.known()) {
    // A spawned behavior's NODE_REPORT registration goes out at the end of the iteration it
    // was spawned in, so its contact's report comes an iteration or two later: silence
    // until then (the original, with its helm-wide contact ledger, does not warn).
    if (now - m_first_look < kContactGrace) return false;
    const std::string msg = "No contact info for contact: " + m_contact;
    if (m_on_no_contact_ok)
      postWMessage(msg);
    else
      postEMessage(msg);
    return false;
  }
  m_cn_info = m_tracker.record();
  const double elapsed = std::max(0.0, now - m_tracker.receivedAt());
  m_cn = m_extrapolate ? extrapolate(m_cn_info.motion(), elapsed, m_decay) : m_cn_info.motion();
  m_report_utc = m_cn_info.utc > 0 ? m_cn_info.utc + elapsed : 0;

  const ContactRelation before = m_rel;
  m_rel = ContactRelation::between(m_os, m_cn);
  if (m_have_rel) {
    const EncounterEvents events = encounterEvents(before, m_rel);
    for (const ContactFlag& f : m_cn_flags)
      if (f.fires(before, m_rel, events)) postFlag(f.flag);
  }
  m_have_rel = true;
  if (!m_spawnx_posted) {
    m_spawnx_posted = true;
    for (const auto& f : m_spawnx_flags) postFlag(f);
  }

  // A spawned behavior may leave when the contact no longer passes its filter (guide
  // 15.2.4); the name is not judged again.
  const bool fails = (m_exit_on_filter_group && !m_filter.groupPasses(m_cn_info.group)) ||
                     (m_exit_on_filter_vtype && !m_filter.typePasses(m_cn_info.type)) ||
                     (m_exit_on_filter_region && !m_filter.regionPasses(m_cn.x, m_cn.y));
  if (fails) {
    setComplete();
    return false;
  }
  return true;
}

double IvPContactBehavior::gradedPriority(double range, double inner, double outer,
                                          PriorityGrade grade) {
  if (range >= outer) return 0;
  if (range <= inner || outer <= inner) return 1;
  const double pct = (outer - range) / (outer - inner);
  switch (grade) {
    case PriorityGrade::Quadratic:
      return pct * pct;
    case PriorityGrade::Quasi:
      return std::pow(pct, 1.5);
    case PriorityGrade::Linear:
      break;
  }
  return pct;
}

bool IvPContactBehavior::parseGrade(const std::string& text, PriorityGrade& grade) {
  const std::string t = tolower(stripBlankEnds(text));
  if (t == "linear")
    grade = PriorityGrade::Linear;
  else if (t == "quadratic")
    grade = PriorityGrade::Quadratic;
  else if (t == "quasi")
    grade = PriorityGrade::Quasi;
  else
    return false;
  return true;
}

void IvPContactBehavior::postAlertRequest(double alert_range, double cpa_range) {
  if (getTemplating() == "disallowed" || getUpdateVar().empty()) return;
  // Only the template itself asks (guide 38.4); an instance spawned from it, named after
  // its contact (avdcol_ + ben), would otherwise register an alert of its own.
  if (!m_contact.empty() && m_descriptor.size() > m_contact.size() &&
      strEnds(m_descriptor, m_contact))
    return;
  std::string request = "id=" + m_descriptor + ", on_flag=" + getUpdateVar() +
                        "=name=$[VNAME] # contact=$[VNAME],alert_range=" + num(alert_range, 2) +
                        ", cpa_range=" + num(cpa_range, 2);
  const std::string filter = m_filter.summary();
  if (!filter.empty()) request += ", " + filter;
  postMessage("BCM_ALERT_REQUEST", request, "repeatable");
}

void IvPContactBehavior::postBearingLine(double relevance) {
  if (!m_bearing_lines || !m_have_rel) return;
  std::string color = "white";
  for (const auto& [c, from] : m_bearing_ramp)
    if (relevance >= from) color = c;
  XYSegList line;
  line.add_vertex(std::round(m_os.x * 10) / 10, std::round(m_os.y * 10) / 10);
  line.add_vertex(std::round(m_cn.x * 10) / 10, std::round(m_cn.y * 10) / 10);
  line.set_label(m_us_name + "_" + m_descriptor);
  line.set_label_color(color);
  line.set_edge_color(color);
  postMessage("VIEW_SEGLIST", line.get_spec(1));
  m_bearing_line_shown = true;
}

void IvPContactBehavior::eraseBearingLine() {
  if (!m_bearing_line_shown) return;
  XYSegList line;
  line.add_vertex(m_os.x, m_os.y);
  line.add_vertex(m_cn.x, m_cn.y);
  line.set_label(m_us_name + "_" + m_descriptor);
  line.set_active(false);
  postMessage("VIEW_SEGLIST", line.get_spec(1));
  m_bearing_line_shown = false;
}

void IvPContactBehavior::postRunXFlags() {
  for (const auto& f : m_runx_flags) postFlag(f);
}

void IvPContactBehavior::postFlag(const MissionFlag& f) {
  const std::string value = expandMacros(f.value);
  if (auto number = f.numberValue(value))
    postMessage(f.var, *number, "repeatable");
  else
    postMessage(f.var, value, "repeatable");
}

void IvPContactBehavior::onSetParamComplete() {
  if (m_priority_wt != m_applied_pwt) m_configured_pwt = m_priority_wt;
}

void IvPContactBehavior::applyPriorityFraction(double fraction) {
  m_priority_wt = m_configured_pwt * std::clamp(fraction, 0.0, 1.0);
  m_applied_pwt = m_priority_wt;
}

void IvPContactBehavior::onIdleState() { eraseBearingLine(); }

void IvPContactBehavior::onCompleteState() { eraseBearingLine(); }

std::string IvPContactBehavior::expandMacros(std::string text) const {
  if (text.find("$[") == std::string::npos) return text;
  const ContactRelation& r = m_rel;
  const std::pair<const char*, std::string> macros[] = {
      {"$[RANGE]", num(r.range, 1)},
      {"$[CONTACT]", m_contact},
      {"$[CN_NAME]", m_contact},
      {"$[CN_GROUP]", m_cn_info.group},
      {"$[CN_VTYPE]", m_cn_info.type},
      {"$[ROC]", num(r.roc, 2)},
      {"$[OS_CN_REL_BNG]", num(r.os_cn_rel_bng, 1)},
      {"$[CN_OS_REL_BNG]", num(r.cn_os_rel_bng, 1)},
      {"$[BNG_RATE]", num(r.bng_rate, 2)},
      {"$[CN_SPD_IN_OS_POS]", num(r.cn_spd_in_os_pos, 2)},
      {"$[OS_FORE_OF_CN]", flag(r.os_fore_of_cn)},
      {"$[OS_AFT_OF_CN]", flag(r.os_aft_of_cn)},
      {"$[OS_PORT_OF_CN]", flag(r.os_port_of_cn)},
      {"$[OS_STAR_OF_CN]", flag(r.os_star_of_cn)},
      {"$[CN_FORE_OF_OS]", flag(r.cn_fore_of_os)},
      {"$[CN_AFT_OF_OS]", flag(r.cn_aft_of_os)},
      {"$[CN_PORT_OF_OS]", flag(r.cn_port_of_os)},
      {"$[CN_STAR_OF_OS]", flag(r.cn_star_of_os)},
      {"$[UTC]", num(m_report_utc, 3)},
      {"$[APWT]", num(std::max(0.0, m_applied_pwt), 3)},
  };
  for (const auto& [macro, value] : macros)
    if (text.find(macro) != std::string::npos) text = findReplace(text, macro, value);
  return IvPBehavior::expandMacros(text);
}
