#include "BHV_StationKeep.h"

#include <cmath>
#include <optional>
#include <tuple>

#include "AngleUtils.h"
#include "BuildUtils.h"
#include "CourseSpeedCoupling.h"
#include "GeomUtils.h"
#include "MBUtils.h"
#include "OwnshipPosition.h"
#include "ShapePatterns.h"
#include "XYFormatUtils.h"
#include "ZAIC_PEAK.h"

namespace {
// Vertices of the rendered circles: round enough to read as circles in a viewer.
constexpr unsigned int kCircleVertices = 36;
// Width over which the speed preference falls from its summit to nothing.
constexpr double kSpeedBaseWidth = 1.0;
}  // namespace

BHV_StationKeep::BHV_StationKeep(IvPDomain domain) : IvPBehavior(domain) {
  IvPBehavior::setParam("name", "station-keep");
  m_domain = subDomain(m_domain, "course,speed");
  addInfoVars("NAV_X, NAV_Y");
  // Listing 35.15's defaults; the user's visual_hints come later and win.
  m_hints.set("vertex_size=1, edge_color=light_blue, edge_size=1, label_color=white");
  m_hints.set("vertex_color=red");
}

bool BHV_StationKeep::setParam(std::string param, std::string value) {
  param = tolower(stripBlankEnds(param));
  value = stripBlankEnds(value);
  const auto refuse = [this](const char* expected) {
    setParamError(std::string("expected ") + expected);
    return false;
  };
  const auto nonNeg = [&](double& target) {
    return setNonNegDoubleOnString(target, value) || refuse("a non-negative number");
  };
  if (param == "station_pt") {
    if (tolower(value) == "present_position") {
      m_station.requestPresentPosition();
      return true;
    }
    const XYPoint pt = string_to_point(value);
    if (!pt.valid()) return refuse("x,y or present_position");
    m_station.setFixed(pt.x(), pt.y());
    return true;
  }
  if (param == "center_activate") {
    bool v = false;
    if (!setBooleanOnString(v, value)) return refuse("true or false");
    m_station.setCenterActivate(v);
    return true;
  }
  if (param == "inner_radius") return nonNeg(m_speed.inner_radius);
  if (param == "outer_radius") return nonNeg(m_speed.outer_radius);
  if (param == "outer_speed") return nonNeg(m_speed.outer_speed);
  if (param == "transit_speed") return nonNeg(m_speed.transit_speed);
  if (param == "swing_time" || param == "hibernation_radius") {
    double v = 0;
    if (!setDoubleOnString(v, value) || !std::isfinite(v)) return refuse("a number");
    if (param == "swing_time")
      m_station.setSwingTime(v);  // clipped to [0, 60], not refused (guide 35.3)
    else
      m_hibernation_radius = v;
    return true;
  }
  // §35.7's own example spells it `visual_hint`.
  if (param == "visual_hints" || param == "visual_hint")
    return m_hints.set(value) || refuse("name=value pairs");
  return false;
}

IvPFunction* BHV_StationKeep::onRunState() {
  const double now = getBufferCurrTime();
  if (!m_activated) {
    m_station.activate();
    m_passive.reset();
    m_activated = true;
  }
  const std::optional<XYPoint> os =
      ownshipPosition(m_info_buffer, [this](const std::string& w) { postWMessage(w); });
  if (!os) return nullptr;
  const double osx = os->x();
  const double osy = os->y();
  const auto station = m_station.update(now, osx, osy);
  if (!station) {
    postWMessage("STATION_POINT_NOT_SET");
    return nullptr;
  }
  m_speed.reconcile();
  std::tie(m_sx, m_sy) = *station;
  const double range = distPointToPoint(osx, osy, m_sx, m_sy);

  double speed = m_speed.desiredSpeed(range);
  if (passive()) {
    const auto mode = m_passive.update(now, range, m_speed.inner_radius, hibernationRadius());
    postMessage("PSKEEP_MODE", PassiveStationKeep::modeName(mode));
    if (mode == PassiveStationKeep::Mode::Hibernating) speed = 0;
  }
  postCircles(true);
  return buildFunction(osx, osy, m_sx, m_sy, speed);
}

IvPFunction* BHV_StationKeep::buildFunction(double osx, double osy, double sx, double sy,
                                            double speed) {
  ZAIC_PEAK spd(subDomain(m_domain, "speed"), "speed");
  spd.setParams(speed, 0, kSpeedBaseWidth, 0, 0, 100);
  ZAIC_PEAK crs(subDomain(m_domain, "course"), "course");
  crs.setValueWrap(true);
  if (speed > 0) {
    crs.setParams(relAng(osx, osy, sx, sy), 0, 180, 0, 0, 100);
  } else {
    // On station, or drifting in passive mode: no heading is preferred (a surfaced UUV
    // may not hold one), so every course rates the same.
    crs.setParams(0, 180, 0, 0, 0, 100);
  }
  std::string warnings;
  IvPFunction* ipf = coupleCourseSpeed(crs, spd, 50, warnings);
  if (!ipf) postWMessage("ZAIC problems: " + warnings);
  return ipf;
}

void BHV_StationKeep::postCircle(const std::string& tag, double radius, bool active) {
  XYPolygon circle = buildRadialPoly(m_sx, m_sy, radius, kCircleVertices);
  if (circle.size() == 0) return;
  circle.set_label(m_us_name + "_" + m_descriptor + "_" + tag);
  circle.set_source(m_descriptor);
  m_hints.apply(circle);
  circle.set_active(active);
  postMessage("VIEW_POLYGON", circle.get_spec(), tag);
}

void BHV_StationKeep::postCircles(bool active) {
  postCircle("inner", m_speed.inner_radius, active);
  postCircle("outer", m_speed.outer_radius, active);
  if (passive()) postCircle("hibernation", hibernationRadius(), active);
  m_circles_shown = active;
}

void BHV_StationKeep::onIdleState() {
  // The next run is a new activation: a center-activated point is taken afresh.
  m_activated = false;
  if (m_circles_shown) postCircles(false);
}

void BHV_StationKeep::onCompleteState() {
  if (m_circles_shown) postCircles(false);
}

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_StationKeep(domain);
}
