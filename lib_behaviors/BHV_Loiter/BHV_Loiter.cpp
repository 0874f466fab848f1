#include "BHV_Loiter.h"

#include <cmath>

#include "AngleUtils.h"
#include "BuildUtils.h"
#include "CourseSpeedCoupling.h"
#include "GeomUtils.h"
#include "MBUtils.h"
#include "OwnshipPosition.h"
#include "ViewPointMarker.h"
#include "XYFormatUtils.h"
#include "ZAIC_PEAK.h"

namespace {
double round1(double v) { return std::round(v * 10) / 10; }
}  // namespace

BHV_Loiter::BHV_Loiter(IvPDomain domain) : IvPBehavior(domain) {
  IvPBehavior::setParam("name", "loiter");
  m_domain = subDomain(m_domain, "course,speed");
  addInfoVars("NAV_X, NAV_Y, NAV_HEADING, NAV_SPEED");
  // The guide's defaults (§26.3.12, Listing 26.12); configured hints are added after
  // these, and a later hint of the same name wins.
  m_hints.set(
      "vertex_size=1, edge_size=1, vertex_color=dodger_blue, edge_color=white,"
      " nextpt_color=yellow, nextpt_lcolor=aqua, nextpt_vertex_size=5");
}

bool BHV_Loiter::setParam(std::string param, std::string value) {
  param = tolower(stripBlankEnds(param));
  value = stripBlankEnds(value);
  if (param == "polygon") return setPolygon(value);
  if (param == "clockwise") return setClockwise(value);
  if (const auto speed_ok = m_speed.setParam(param, value)) return *speed_ok;
  if (param == "capture_radius" || param == "radius" || param == "slip_radius" ||
      param == "nm_radius" || param == "acquire_dist") {
    double d = 0;
    if (!setNonNegDoubleOnString(d, value)) return false;
    if (param == "acquire_dist")
      m_engine.setAcquireDist(d);
    else if (param == "capture_radius" || param == "radius")
      m_engine.setCaptureRadius(d);
    else
      m_engine.setSlipRadius(d);
    return true;
  }
  if (param == "spiral_factor") {
    double f = 0;
    if (!setDoubleOnString(f, value)) return false;
    m_engine.setSpiralFactor(f);
    return true;
  }
  if (param == "center_activate") return setBooleanOnString(m_center_activate, value);
  if (param == "center_assign") {
    const XYPoint pt = string_to_point(value);
    if (!pt.valid()) return false;
    assignCenter(pt.x(), pt.y());
    return true;
  }
  if (param == "xcenter_assign" || param == "ycenter_assign") {
    double v = 0;
    if (!setDoubleOnString(v, value)) return false;
    if (param == "xcenter_assign")
      assignCenter(v, std::nullopt);
    else
      assignCenter(std::nullopt, v);
    return true;
  }
  // Not in the guide; the original's m2_berta sets `ipf_type = zaic_spd` (its speed function
  // then rises steeply from rest to 85% at the first speed step and on to the full utility at
  // the loiter speed). Ours accepts the names and builds its usual peak (docs/loiter.md).
  if (param == "ipf_type") return value == "zaic" || value == "zaic_peak" || value == "zaic_spd";
  if (param == "post_suffix") {
    if (strContainsWhite(value)) return false;
    m_post_suffix = (value.empty() || value[0] == '_') ? value : "_" + value;
    return true;
  }
  if (param == "visual_hints") return m_hints.set(value);
  return false;
}

bool BHV_Loiter::setPolygon(const std::string& value) {
  // string_to_poly only returns convex polygons; the orbit logic relies on that.
  const XYPolygon poly = string_to_poly(value);
  if (poly.size() < 3) return false;
  m_engine.setPolygon(poly);
  if (m_pending_cx || m_pending_cy) assignCenter(m_pending_cx, m_pending_cy);
  m_pending_cx.reset();
  m_pending_cy.reset();
  return true;
}

bool BHV_Loiter::setClockwise(const std::string& value) {
  const std::string v = tolower(value);
  if (v == "best") {
    m_clockwise_best = true;
    return true;
  }
  bool clockwise = true;
  if (!setBooleanOnString(clockwise, v)) return false;
  m_clockwise_best = false;
  m_engine.setClockwise(clockwise);
  return true;
}

void BHV_Loiter::assignCenter(std::optional<double> x, std::optional<double> y) {
  if (m_engine.empty()) {
    if (x) m_pending_cx = x;
    if (y) m_pending_cy = y;
    return;
  }
  const XYPolygon& poly = m_engine.getPolygon();
  m_engine.setCenter(x.value_or(poly.get_centroid_x()), y.value_or(poly.get_centroid_y()));
}

void BHV_Loiter::activate(double osx, double osy) {
  if (m_center_activate) m_engine.setCenter(osx, osy);
  if (m_clockwise_best) {
    // Without a heading the direction stays as it was (clockwise unless set otherwise).
    bool okh = false;
    const double heading = getBufferDoubleVal("NAV_HEADING", okh);
    if (okh)
      m_engine.setClockwise(LoiterEngine::bestClockwise(m_engine.getPolygon(), osx, osy, heading));
  }
  m_engine.resetAcquire();
}

IvPFunction* BHV_Loiter::onRunState() {
  const std::optional<XYPoint> os =
      ownshipPosition(m_info_buffer, [this](const std::string& w) { postWMessage(w); });
  if (!os) return nullptr;
  const double osx = os->x();
  const double osy = os->y();
  if (m_engine.empty()) {
    postWMessage("No loiter polygon given.");
    return nullptr;
  }
  if (m_idle) {
    activate(osx, osy);
    m_idle = false;
  }
  m_engine.update(osx, osy);
  postStatus(osx, osy);
  postViewPolygon();
  postViewPoint(true);
  return buildFunction(osx, osy);
}

void BHV_Loiter::postStatus(double osx, double osy) {
  const unsigned int index = m_engine.getCurrVertex();
  const bool acquire = m_engine.inAcquireMode();
  postMessage(suffixed("LOITER_REPORT"),
              "index=" + uintToString(index) +
                  ",capture_hits=" + uintToString(m_engine.getCaptureHits()) +
                  ",nonmono_hits=" + uintToString(m_engine.getNonmonoHits()) +
                  ",acquire_mode=" + (acquire ? "true" : "false"));
  postMessage(suffixed("LOITER_INDEX"), static_cast<double>(index));
  postMessage(suffixed("LOITER_ACQUIRE"), acquire ? 1.0 : 0.0);
  postMessage(suffixed("LOITER_MODE"), m_engine.getMode());
  // The distance to the vertex headed for, as the original posts it each iteration.
  const XYPoint target = m_engine.getTarget();
  postMessage(suffixed("LOITER_DIST_TO_VERT"), distPointToPoint(osx, osy, target.x(), target.y()));
  const double dist = m_engine.getDistToPoly();
  postMessage(suffixed("LOITER_DIST_TO_POLY"), round1(dist));
  // "At present speed and trajectory": along the present heading to the boundary. With no
  // heading, no speed, or a heading that misses the polygon there is no ETA to post.
  if (dist == 0) {
    postMessage(suffixed("LOITER_ETA_TO_POLY"), 0.0);
    return;
  }
  bool okh = false;
  bool oks = false;
  const double heading = getBufferDoubleVal("NAV_HEADING", okh);
  const double speed = getBufferDoubleVal("NAV_SPEED", oks);
  if (!okh || !oks || speed <= 0) return;
  const double along = m_engine.getPolygon().dist_to_poly(osx, osy, heading);
  if (along >= 0) postMessage(suffixed("LOITER_ETA_TO_POLY"), round1(along / speed));
}

void BHV_Loiter::postViewPolygon() {
  // In traversal order and labelled <vehicle>_<behavior> unless a `label` hint says
  // otherwise, whatever the polygon's own label, as the original's (Delta's DUDLEY_LOITER
  // polygon is posted as henry_loiter).
  XYPolygon poly = m_engine.getTraversalPolygon();
  poly.set_label(m_us_name + "_" + m_descriptor);
  m_hints.apply(poly);
  postMessage("VIEW_POLYGON", poly.get_spec());
}

void BHV_Loiter::postViewPoint(bool active) {
  XYPoint next = viewPointMarker(m_engine.empty() ? XYPoint(0, 0) : m_engine.getTarget(), m_us_name,
                                 "nextpt", "loiter", m_descriptor, active);
  m_hints.apply(next, "nextpt_");
  postMessage("VIEW_POINT", next.get_spec());
}

void BHV_Loiter::onIdleState() {
  if (!m_idle && !m_engine.empty()) {
    postViewPoint(false);
    postMessage(suffixed("LOITER_MODE"), "idle");  // as the original, on leaving the loiter
  }
  m_idle = true;
}

void BHV_Loiter::onCompleteState() { postViewPoint(false); }

IvPFunction* BHV_Loiter::buildFunction(double osx, double osy) {
  const XYPoint next = m_engine.getTarget();
  const double speed = m_speed.get();
  const IvPDomain speed_domain = subDomain(m_domain, "speed");
  ZAIC_PEAK spd(speed_domain, "speed");
  setLoiterSpeedPeak(spd, speed, speed_domain.getVarDelta(0));
  ZAIC_PEAK crs(subDomain(m_domain, "course"), "course");
  setLoiterCoursePeak(crs, relAng(osx, osy, next.x(), next.y()));
  std::string warnings;
  IvPFunction* ipf = coupleCourseSpeed(crs, spd, 50, warnings);
  if (!ipf) postWMessage("ZAIC problems: " + warnings);
  return ipf;
}

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_Loiter(domain);
}
