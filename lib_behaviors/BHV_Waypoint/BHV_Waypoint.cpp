#include "BHV_Waypoint.h"

#include <algorithm>
#include <cmath>

#include "AngleUtils.h"
#include "BuildUtils.h"
#include "CourseSpeedCoupling.h"
#include "GeomUtils.h"
#include "MBUtils.h"
#include "OF_Coupler.h"
#include "OwnshipPosition.h"
#include "TrackLine.h"
#include "ViewPointMarker.h"
#include "XYFormatUtils.h"
#include "ZAIC_PEAK.h"

BHV_Waypoint::BHV_Waypoint(IvPDomain domain) : IvPBehavior(domain) {
  IvPBehavior::setParam("name", "waypoint");
  m_domain = subDomain(m_domain, "course,speed");
  addInfoVars("NAV_X, NAV_Y, NAV_HEADING, NAV_SPEED");
}

bool BHV_Waypoint::setParam(std::string param, std::string value) {
  param = tolower(stripBlankEnds(param));
  value = stripBlankEnds(value);
  if (param == "points" || param == "polygon" || param == "point") return setPoints(param, value);
  if (const auto speed_ok = m_speed.setParam(param, value)) return *speed_ok;
  if (param == "capture_radius" || param == "radius") {
    double r = 0;
    if (!setNonNegDoubleOnString(r, value)) return false;
    m_engine.setCaptureRadius(r);
    return true;
  }
  if (param == "slip_radius" || param == "nm_radius") {
    double r = 0;
    if (!setNonNegDoubleOnString(r, value)) return false;
    m_engine.setSlipRadius(r);
    return true;
  }
  if (param == "capture_line") {
    const std::string v = tolower(value);
    if (v == "true")
      m_engine.setCaptureLine(WaypointEngine::CaptureLine::On);
    else if (v == "false")
      m_engine.setCaptureLine(WaypointEngine::CaptureLine::Off);
    else if (v == "absolute")
      m_engine.setCaptureLine(WaypointEngine::CaptureLine::Absolute);
    else
      return false;
    return true;
  }
  if (param == "lead") return setDoubleOnString(m_lead, value);
  if (param == "lead_damper") return setDoubleOnString(m_lead_damper, value);
  if (param == "lead_to_start") return setBooleanOnString(m_lead_to_start, value);
  if (param == "crs_spd_zaic_ratio") {
    double ratio = 0;
    if (!setDoubleOnString(ratio, value) || ratio < 1 || ratio > 99) return false;
    m_crs_spd_ratio = ratio;
    return true;
  }
  if (param == "order") {
    const std::string v = tolower(value);
    if (v != "normal" && v != "reverse" && v != "reversed" && v != "toggle") return false;
    m_engine.setToggle(v == "toggle");
    m_engine.setReverse(v == "reverse" || v == "reversed");
    return true;
  }
  if (param == "repeat") {
    if (tolower(value) == "forever") {
      m_engine.setRepeatForever(true);
      IvPBehavior::setParam("perpetual", "true");
      return true;
    }
    unsigned int repeat = 0;
    if (!setUIntOnString(repeat, value)) return false;
    m_engine.setRepeatForever(false);
    m_engine.setRepeat(repeat);
    // Repeating only makes sense if the behavior outlives its first completion.
    if (repeat > 0) IvPBehavior::setParam("perpetual", "true");
    return true;
  }
  if (param == "post_suffix") {
    if (strContainsWhite(value)) return false;
    m_post_suffix = (value.empty() || value[0] == '_') ? value : "_" + value;
    return true;
  }
  if (param == "wpt_status_var") return setNonWhiteVarOnString(m_status_var, value);
  if (param == "wpt_index_var") return setNonWhiteVarOnString(m_index_var, value);
  if (param == "wpt_dist_to_prev") return setNonWhiteVarOnString(m_dist_to_prev_var, value);
  if (param == "wpt_dist_to_next") return setNonWhiteVarOnString(m_dist_to_next_var, value);
  if (param == "wptflag" || param == "cycleflag") {
    auto flag = VarDataPair::parseFlag(value);
    if (!flag) return false;
    (param == "wptflag" ? m_wpt_flags : m_cycle_flags).push_back(*flag);
    return true;
  }
  if (param == "wptflag_on_start") return setBooleanOnString(m_wptflag_on_start, value);
  if (param == "spawnx_flag" || param == "spawnxflag") {
    auto flag = VarDataPair::parseFlag(value);
    if (!flag) return false;
    m_spawnx_flags.push_back(*flag);
    return true;
  }
  if (param == "efficiency_measure") {
    const std::string v = tolower(value);
    if (v != "off" && v != "all") {
      setParamError("expected off or all");
      return false;
    }
    m_measure_efficiency = v == "all";
    m_efficiency.clear();
    return true;
  }
  if (param == "visual_hints") return m_hints.set(value);
  return false;
}

bool BHV_Waypoint::setPoints(const std::string& param, const std::string& value) {
  XYSegList points;
  if (param == "point") {
    const XYPoint pt = string_to_point(value);
    if (!pt.valid()) return false;
    points.add_vertex(pt);
  } else {
    points = string_to_seglist(value);
    if (!points.valid()) points = string_to_poly_general(value);
  }
  if (!points.valid()) return false;
  m_engine.setSegList(points);
  m_first_run = true;
  m_efficiency.abandonLeg();  // a new route: the next leg starts where the vehicle is
  return true;
}

std::string BHV_Waypoint::suffixed(const std::string& var) const { return var + m_post_suffix; }

void BHV_Waypoint::startRoute(double osx, double osy) {
  // The first leg starts where the vehicle is when the behavior first runs.
  m_engine.setPrevPoint(osx, osy);
  m_first_run = false;
  m_reached = m_next = m_engine.getPoint();
  m_odo = 0;
  m_efficiency.abandonLeg();
  XYSegList points = m_engine.getSegList();
  points.set_label(m_us_name + "_" + m_descriptor);
  m_hints.apply(points);
  postMessage("VIEW_SEGLIST", points.get_spec());
}

IvPFunction* BHV_Waypoint::onRunState() {
  const std::optional<XYPoint> os =
      ownshipPosition(m_info_buffer, [this](const std::string& w) { postWMessage(w); });
  if (!os) return nullptr;
  const double osx = os->x();
  const double osy = os->y();
  if (m_engine.empty()) {
    postWMessage("No waypoints given.");
    return nullptr;
  }
  m_osx = osx;
  m_osy = osy;
  postSpawnxFlags();
  const bool starting = m_first_run;
  if (starting) startRoute(osx, osy);
  if (m_odo_from) m_odo += distPointToPoint(m_odo_from->x(), m_odo_from->y(), osx, osy);
  m_odo_from = XYPoint(osx, osy);

  const auto status = m_engine.setNextWaypoint(osx, osy);
  using Status = WaypointEngine::Status;
  const bool completed = status == Status::Completed;
  const bool arrived = status == Status::Advanced || status == Status::Cycled || completed;
  if (arrived) {
    m_reached = m_engine.getPrevPoint();
    m_next = completed ? m_reached : m_engine.getPoint();
    if (m_measure_efficiency) {
      const auto report =
          m_efficiency.arrival(osx, osy, getBufferCurrTime(), m_odo, m_speed.configured());
      if (report) postEfficiency(*report);
    }
    m_odo = 0;
  }
  postMessage(suffixed("WPT_ODO"), m_odo);
  if (starting && m_wptflag_on_start) postFlagList(m_wpt_flags);

  if (completed) {
    // The original's order: the status, the cycle flags, the end flags, then the waypoint
    // flags of the last point.
    postMessage(suffixed(m_status_var), "behavior-name=" + m_descriptor + ",completed",
                "repeatable");
    postFlagList(m_cycle_flags);
    setComplete();
    postFlagList(m_wpt_flags);
    postMessage(suffixed("CYCLE_INDEX"), static_cast<double>(m_engine.getCycles()));
    m_engine.reset();
    m_first_run = true;
    m_odo_from.reset();
    postViewPoints(false);
    return nullptr;
  }
  if (arrived) postFlagList(m_wpt_flags);
  if (status == Status::Cycled) {
    postFlagList(m_cycle_flags);
    postMessage(suffixed("CYCLE_INDEX"), static_cast<double>(m_engine.getCycles()));
    postMessage(suffixed(m_status_var), "behavior-name=" + m_descriptor + ",cycled", "repeatable");
  }

  const XYPoint next = m_engine.getPoint();
  const bool track =
      m_lead > 0 && (m_engine.getCurrIndex() > 0 || m_engine.getCycles() > 0 || m_lead_to_start);
  const XYPoint steer =
      track ? trackLinePoint(m_engine.getPrevPoint(), next, osx, osy, m_lead, m_lead_damper) : next;
  postStatus(osx, osy);
  postViewPoints(true, steer);
  IvPFunction* ipf = buildFunction(osx, osy, steer);
  if (!ipf) postWMessage("Problem Creating the IvP Function");
  return ipf;
}

void BHV_Waypoint::postStatus(double osx, double osy) {
  const XYPoint next = m_engine.getPoint();
  const double dist = distPointToPoint(osx, osy, next.x(), next.y());
  // The estimate is at the vehicle's present speed, as the original's (inf when stopped).
  bool ok = false;
  const double speed = getBufferDoubleVal("NAV_SPEED", ok);
  const std::string eta = (ok && speed > 0) ? doubleToString(dist / speed, 0) : "inf";
  postMessage(suffixed(m_status_var), "vname=" + m_us_name + ",behavior-name=" + m_descriptor +
                                          ",index=" + uintToString(m_engine.getCurrIndex()) +
                                          ",hits=" + uintToString(m_engine.getCaptureHits()) + "/" +
                                          uintToString(m_engine.getTotalHits()) +
                                          ",cycles=" + uintToString(m_engine.getCycles()) +
                                          ",dist=" + doubleToString(dist, 0) + ",eta=" + eta);
  postMessage(suffixed(m_index_var), static_cast<double>(m_engine.getCurrIndex()));
  if (!m_dist_to_next_var.empty()) postMessage(m_dist_to_next_var, dist);
  if (!m_dist_to_prev_var.empty()) {
    const XYPoint& prev = m_engine.getPrevPoint();
    postMessage(m_dist_to_prev_var, distPointToPoint(osx, osy, prev.x(), prev.y()));
  }
}

void BHV_Waypoint::postEfficiency(const LegEfficiency::Report& r) {
  const std::string who = "vname=" + m_us_name + ", bhv_name=" + m_descriptor + ", ";
  postMessage(suffixed("WPT_EFF_SUMM_LEG"), who + r.leg.summary(), "repeatable");
  postMessage(suffixed("WPT_EFF_SUMM_ALL"), who + r.all.summary(), "repeatable");
  const std::pair<const char*, double> ratios[] = {{"WPT_EFF_DIST_ALL", r.all.effDist()},
                                                   {"WPT_EFF_TIME_ALL", r.all.effTime()},
                                                   {"WPT_EFF_DIST_LEG", r.leg.effDist()},
                                                   {"WPT_EFF_TIME_LEG", r.leg.effTime()}};
  for (const auto& [var, value] : ratios) postMessage(suffixed(var), value, "repeatable");
}

std::string BHV_Waypoint::expandMacros(std::string text) const {
  const std::pair<const char*, double> macros[] = {
      {"OSX", m_osx},       {"OSY", m_osy},        {"NX", m_next.x()},
      {"NY", m_next.y()},   {"PX", m_reached.x()}, {"PY", m_reached.y()},
      {"X", m_reached.x()}, {"Y", m_reached.y()},  {"SPEED", m_speed.configured()}};
  for (const auto& [name, v] : macros) {
    const std::string value = doubleToStringX(v, 3);
    text = findReplace(text, std::string("$[") + name + "]", value);
    text = findReplace(text, std::string("$(") + name + ")", value);
  }
  return IvPBehavior::expandMacros(text);
}

void BHV_Waypoint::postViewPoints(bool active, const XYPoint& steer) {
  XYPoint next = viewPointMarker(m_engine.empty() ? XYPoint(0, 0) : m_engine.getPoint(), m_us_name,
                                 "nextpt", "waypoint", m_descriptor, active);
  m_hints.apply(next, "nextpt_");
  postMessage("VIEW_POINT", next.get_spec());
  // The steering point only helps when it is visibly apart from the waypoint.
  const XYPoint& at = steer.valid() ? steer : next;
  const bool show = active && distPointToPoint(at.x(), at.y(), next.x(), next.y()) > 5;
  const XYPoint track = viewPointMarker(at, m_us_name, "trackpt", "waypoint", m_descriptor, show);
  postMessage("VIEW_POINT", track.get_spec(), "trackpt");
}

void BHV_Waypoint::postSpawnxFlags() {
  if (m_spawnx_posted || m_spawnx_flags.empty()) return;
  if (const std::optional<XYPoint> os = ownshipPosition(m_info_buffer)) {
    m_osx = os->x();
    m_osy = os->y();
  }
  m_spawnx_posted = true;
  postFlagList(m_spawnx_flags);
}

void BHV_Waypoint::onIdleState() {
  postSpawnxFlags();
  // Travel while idle is none of this behavior's doing: neither the odometer nor the leg
  // being measured counts it.
  m_efficiency.abandonLeg();
  m_odo_from.reset();
  if (!m_engine.empty()) postViewPoints(false);
}

void BHV_Waypoint::onCompleteState() { postViewPoints(false); }

IvPFunction* BHV_Waypoint::buildFunction(double osx, double osy, const XYPoint& steer) {
  const double speed = m_speed.get();
  ZAIC_PEAK spd(subDomain(m_domain, "speed"), "speed");
  setCruiseSpeedPeak(spd, speed);
  ZAIC_PEAK crs(subDomain(m_domain, "course"), "course");
  setTransitCoursePeak(crs, relAng(osx, osy, steer.x(), steer.y()));
  bool okh = false;
  const double heading = getBufferDoubleVal("NAV_HEADING", okh);
  if (okh) {
    // A mild preference for the present heading keeps turns decisive, not dithering.
    const int i = crs.addComponent();
    crs.setParams(angle360(heading), 30, 180, 5, 0, 20, i);
  }
  IvPFunction* spd_ipf = spd.extractIvPFunction();
  IvPFunction* crs_ipf = crs.extractIvPFunction();
  if (!spd_ipf || !crs_ipf) {
    delete spd_ipf;
    delete crs_ipf;
    postWMessage("ZAIC problems: " + spd.getWarnings() + crs.getWarnings());
    return nullptr;
  }
  OF_Coupler coupler;
  return coupler.couple(crs_ipf, spd_ipf, m_crs_spd_ratio, 100 - m_crs_spd_ratio);
}

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_Waypoint(domain);
}
