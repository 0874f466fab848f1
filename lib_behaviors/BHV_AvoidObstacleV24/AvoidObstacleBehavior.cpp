#include "AvoidObstacleBehavior.h"

#include <algorithm>
#include <cmath>

#include "AvoidanceFunction.h"
#include "BuildUtils.h"
#include "MBUtils.h"
#include "ObstacleGeometry.h"
#include "XYFormatUtils.h"

namespace {
// How far inside ownship's range a buffer is drawn in when ownship is already within it
// (the original draws both buffers 1 m short of ownship then, its Bo-Alpha log shows), so
// that the candidates keeping their distance still rate well.
constexpr double kBufferMargin = 1;

std::string fixed2(double v) { return doubleToString(v, 2); }
}  // namespace

AvoidObstacleBehavior::AvoidObstacleBehavior(IvPDomain domain)
    : IvPBehavior(subDomain(domain, "course,speed")) {
  addInfoVars("NAV_X, NAV_Y, NAV_SPEED, NAV_HEADING, OBM_RESOLVED");
}

double AvoidObstacleBehavior::priorityFraction(double range, double inner, double outer,
                                               Grade grade) {
  if (range >= outer) return 0;
  if (range <= inner || outer <= inner) return 1;
  const double pct = (outer - range) / (outer - inner);
  switch (grade) {
    case Grade::Quadratic:
      return pct * pct;
    case Grade::Quasi:
      return std::pow(pct, 1.5);
    case Grade::Linear:
      break;
  }
  return pct;
}

bool AvoidObstacleBehavior::setParam(std::string param, std::string value) {
  if (IvPBehavior::setParam(param, value)) return true;
  param = tolower(stripBlankEnds(param));
  value = stripBlankEnds(value);
  if (param == "polygon" || param == "poly") {
    XYPolygon poly = string_to_poly(value);
    if (poly.size() < 3) {
      setParamError("not a convex polygon");
      return false;
    }
    m_obstacle = poly;
    return true;
  }
  if (param == "id" || param == "obstacle_id") return !(m_id = value).empty();
  if (param == "allowable_ttc") return setPosDoubleOnString(m_allowable_ttc, value);
  if (param == "min_util_cpa_dist") return setNonNegDoubleOnString(m_min_util_cpa, value);
  if (param == "max_util_cpa_dist") return setNonNegDoubleOnString(m_max_util_cpa, value);
  if (param == "buffer_dist") {
    // The V21 form: one buffer, regarded as the obstacle; full utility at twice it.
    double d = 0;
    if (!setNonNegDoubleOnString(d, value)) return false;
    m_min_util_cpa = d;
    m_max_util_cpa = 2 * d;
    return true;
  }
  if (param == "turn_radius") return setNonNegDoubleOnString(m_turn_radius, value);
  if (param == "pwt_inner_dist") return setNonNegDoubleOnString(m_pwt_inner, value);
  if (param == "pwt_outer_dist") return setNonNegDoubleOnString(m_pwt_outer, value);
  if (param == "completed_dist") return setPosDoubleOnString(m_completed_dist, value);
  if (param == "pwt_grade") {
    const std::string g = tolower(value);
    if (g == "linear") return m_grade = Grade::Linear, true;
    if (g == "quadratic") return m_grade = Grade::Quadratic, true;
    if (g == "quasi") return m_grade = Grade::Quasi, true;
    return false;
  }
  if (param == "use_refinery") {
    bool ignored = false;  // the function is always built from exact values (see docs)
    return setBooleanOnString(ignored, value);
  }
  if (param == "draw_buff_min_poly") return setBooleanOnString(m_draw_buff_min, value);
  if (param == "draw_buff_max_poly") return setBooleanOnString(m_draw_buff_max, value);
  if (param == "visual_hints") return m_hints.set(value);
  if (param == "rng_flag") {
    RangeFlag f;
    std::string text = value;
    if (strBegins(text, "@")) text = text.substr(1);
    if (strBegins(text, "<")) {
      text = text.substr(1);
      const std::string number = biteStringX(text, ' ');
      if (!setNonNegDoubleOnString(f.range, number)) return false;
    }
    auto pair = VarDataPair::parseFlag(text);
    if (!pair) return false;
    f.pair = *pair;
    m_rng_flags.push_back(f);
    return true;
  }
  if (param == "cpa_flag") {
    auto pair = VarDataPair::parseFlag(value);
    if (!pair) return false;
    m_cpa_flags.push_back(*pair);
    return true;
  }
  return false;
}

void AvoidObstacleBehavior::onSetParamComplete() {
  // A priority set by the block (not the one this behavior applied) is the new maximum.
  if (m_priority_wt != m_applied_pwt) m_configured_pwt = m_priority_wt;
  if (m_max_util_cpa < m_min_util_cpa) m_max_util_cpa = m_min_util_cpa;
  if (m_pwt_outer < m_pwt_inner) m_pwt_outer = m_pwt_inner;
  if (m_id.empty()) m_id = m_obstacle.get_label();
  if (m_obstacle.get_label().empty()) m_obstacle.set_label(m_id);
}

void AvoidObstacleBehavior::onHelmStart() {
  // Only the template (no obstacle yet) asks; its spawned instances share the request.
  if (getTemplating() != "spawn" || getUpdateVar().empty() || m_obstacle.size() > 0) return;
  postMessage("OBM_ALERT_REQUEST", "name=" + m_descriptor + ",update_var=" + getUpdateVar() +
                                       ",alert_range=" + doubleToStringX(m_pwt_outer, 2));
}

void AvoidObstacleBehavior::postSettingsOnce() {
  if (m_settings_posted) return;
  m_settings_posted = true;
  postMessage(
      "BHV_SETTINGS",
      "type=" + m_behavior_type + ",name=" + m_descriptor +
          ",allowable_ttc=" + fixed2(m_allowable_ttc) + ",min_util_cpa=" + fixed2(m_min_util_cpa) +
          ",max_util_cpa=" + fixed2(m_max_util_cpa) + ",pwt_outer_dist=" + fixed2(m_pwt_outer) +
          ",pwt_inner_dist=" + fixed2(m_pwt_inner) + ",completed_dist=" + fixed2(m_completed_dist));
}

bool AvoidObstacleBehavior::resolved() {
  bool ok = false;
  const std::string id = getBufferStringVal("OBM_RESOLVED", ok);
  // Only a notice given since this behavior started counts: an older one was for an
  // earlier obstacle of the same id.
  if (!ok || m_id.empty() || stripBlankEnds(id) != m_id) return false;
  return getBufferTimeVal("OBM_RESOLVED") <= getBufferCurrTime() - m_start_time;
}

IvPFunction* AvoidObstacleBehavior::onRunState() {
  const double now = getBufferCurrTime();
  if (m_start_time < 0) m_start_time = now;
  postSettingsOnce();
  if (resolved()) {
    postMessage("NOTED_RESOLVED", m_id);
    setComplete();
    return nullptr;
  }
  if (m_obstacle.size() < 3) {
    postWMessage("No obstacle polygon");
    return nullptr;
  }
  bool okx = false, oky = false;
  const double x = getBufferDoubleVal("NAV_X", okx);
  const double y = getBufferDoubleVal("NAV_Y", oky);
  if (!okx || !oky) {
    postWMessage("No ownship NAV_X/NAV_Y in info_buffer");
    return nullptr;
  }
  m_prev_range = m_range;
  m_range = m_obstacle.dist_to_poly(x, y);
  postFlagsAt(m_range);
  if (m_range > m_completed_dist) {
    setComplete();
    return nullptr;
  }
  const double fraction = priorityFraction(m_range, m_pwt_inner, m_pwt_outer, m_grade);
  m_applied_pwt = m_priority_wt = m_configured_pwt * fraction;
  if (fraction <= 0) {
    erase();
    return nullptr;
  }
  AvoidanceModel model;
  model.os_x = x;
  model.os_y = y;
  model.obstacle = m_obstacle;
  model.allowable_ttc = m_allowable_ttc;
  model.min_path = m_max_util_cpa;  // never less than the outer buffer's depth
  bool oks = false;
  const double speed = getBufferDoubleVal("NAV_SPEED", oks);
  model.os_speed = oks ? std::max(0.0, speed) : 0;
  // The turn onto each course: without a heading, straight lines from ownship.
  bool okh = false;
  model.os_heading = getBufferDoubleVal("NAV_HEADING", okh);
  model.turn_radius = okh ? m_turn_radius : 0;
  // Ownship within a buffer: the buffer is drawn in short of ownship, else every candidate
  // would rate alike (the worst) and the function would say nothing.
  const double inside = std::max(0.0, m_range - kBufferMargin);
  model.min_util_cpa = std::min(m_min_util_cpa, inside);
  model.max_util_cpa = std::max(model.min_util_cpa, std::min(m_max_util_cpa, inside));
  AvoidanceBuild build = buildAvoidanceFunction(m_domain, model);
  if (build.flat && build.level < 100 && m_range > 0) {
    // No candidate keeps off the buffers (close in and facing the obstacle, no turn clears
    // them): rated by how far each stays off the polygon itself, rather than saying nothing
    // and leaving the vehicle to the other behaviors (Bo-Alpha: straight through it).
    model.min_util_cpa = 0;
    model.max_util_cpa = m_range;
    build = buildAvoidanceFunction(m_domain, model);
  }
  if (!build.error.empty()) {
    postWMessage("AvoidObstacle: " + build.error);
    return nullptr;
  }
  if (!build.function) {  // flat: nothing to say this iteration
    erase();
    return nullptr;
  }
  draw(model.min_util_cpa, model.max_util_cpa);
  return build.function;
}

void AvoidObstacleBehavior::postFlagsAt(double range) {
  for (const RangeFlag& f : m_rng_flags)
    if (f.range < 0 || range < f.range) postFlagList({f.pair});
  // The closest point of approach: the range stops falling.
  if (m_prev_range >= 0) {
    if (range < m_prev_range) {
      m_closing = true;
    } else if (range > m_prev_range && m_closing) {
      m_closing = false;
      postFlagList(m_cpa_flags);
    }
  }
}

void AvoidObstacleBehavior::onIdleState() {
  postSettingsOnce();
  erase();
}

void AvoidObstacleBehavior::onCompleteState() { erase(); }

std::string AvoidObstacleBehavior::expandMacros(std::string text) const {
  text = findReplace(text, "$[RNG]", doubleToStringX(std::max(0.0, m_range), 2));
  text = findReplace(text, "$[OID]", m_id);
  return IvPBehavior::expandMacros(text);
}

PolygonStyle AvoidObstacleBehavior::style(const std::string& kind) const {
  // The defaults the original posts (Bo-Alpha log), then the generic hints, then the
  // polygon's own: obst_ / obstacle_, buff_min_ / buffer_min_, buff_max_ / buffer_max_.
  PolygonStyle s{"white", "gray50", "gray50", kind == "obst" ? "gray60" : "gray70", 0, 1, -1};
  const std::string longer = kind == "obst"       ? "obstacle_"
                             : kind == "buff_min" ? "buffer_min_"
                                                  : "buffer_max_";
  for (const std::string& field : PolygonStyle::fields()) {
    for (const std::string& key : {kind + "_" + field, longer + field, field}) {
      const std::string v = m_hints.get(key);
      if (!v.empty() && s.set(field, v)) break;
    }
  }
  return s;
}

void AvoidObstacleBehavior::draw(double mid, double rim) {
  const std::string label = m_obstacle.get_label();
  postMessage("VIEW_POLYGON", polygonViewSpec(m_obstacle, label, style("obst")), label);
  if (m_draw_buff_min)
    postMessage(
        "VIEW_POLYGON",
        polygonViewSpec(bufferedPolygon(m_obstacle, mid), label + "_mid_poly", style("buff_min")),
        label + "_mid_poly");
  if (m_draw_buff_max)
    postMessage(
        "VIEW_POLYGON",
        polygonViewSpec(bufferedPolygon(m_obstacle, rim), label + "_rim_poly", style("buff_max")),
        label + "_rim_poly");
  m_drawn = true;
}

void AvoidObstacleBehavior::erase() {
  if (!m_drawn) return;
  m_drawn = false;
  const std::string label = m_obstacle.get_label();
  postMessage("VIEW_POLYGON", erasedPolygonSpec(label), label);
  if (m_draw_buff_min)
    postMessage("VIEW_POLYGON", erasedPolygonSpec(label + "_mid_poly"), label + "_mid_poly");
  if (m_draw_buff_max)
    postMessage("VIEW_POLYGON", erasedPolygonSpec(label + "_rim_poly"), label + "_rim_poly");
}
