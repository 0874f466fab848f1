// A safety envelope (guide ch. 25): the helm is halted (all-stop) past a maximum mission
// time or depth, under a minimum altitude, or outside the halt polygon; outside the save
// polygon the behavior steers the vehicle back in; inside it, it does nothing. The checks
// run in the guide's order (Algorithm 1) and a breach holds until an operator's `reset`.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "ConvexBuffer.h"
#include "FlagLists.h"
#include "GeomUtils.h"
#include "IvPBehavior.h"
#include "MBUtils.h"
#include "OF_Coupler.h"
#include "RecoveryHeadings.h"
#include "ShapePatterns.h"
#include "VisualHints.h"
#include "XYFormatUtils.h"
#include "XYPolygon.h"
#include "ZAIC_PEAK.h"
#include "ZAIC_Vector.h"

namespace {

// Distance from (x, y) to the polygon's boundary, inside or out.
double boundaryDistance(const XYPolygon& poly, double x, double y) {
  double best = -1;
  for (unsigned int i = 0; i < poly.edge_count(); ++i) {
    double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
    poly.get_edge(i, x1, y1, x2, y2);
    const double d = distPointToSeg(x1, y1, x2, y2, x, y);
    best = best < 0 ? d : std::min(best, d);
  }
  return best;
}

// The guide's defaults for the five polygons it draws (25.5), overridden by visual_hints.
const char* const kDefaultHints[] = {"vertex_size=0",
                                     "edge_size=1",
                                     "vertex_color=gray50",
                                     "edge_color=gray50",
                                     "label_color=off",
                                     "core_edge_color=gray30",
                                     "save_edge_color=gray50",
                                     "halt_edge_color=pink",
                                     "save_status_edge_color=yellow",
                                     "halt_status_edge_color=red"};

class BHV_OpRegionV24 : public IvPBehavior {
 public:
  explicit BHV_OpRegionV24(IvPDomain domain) : IvPBehavior(domain) {
    IvPBehavior::setParam("name", "opregion");
    addInfoVars("NAV_X, NAV_Y, NAV_HEADING, NAV_SPEED, NAV_DEPTH, NAV_ALTITUDE");
    for (const char* hint : kDefaultHints) m_hints.set(hint);
  }

  bool setParam(std::string param, std::string value) override {
    param = tolower(stripBlankEnds(param));
    value = stripBlankEnds(value);
    if (param == "core_poly" || param == "save_poly" || param == "halt_poly") {
      const XYPolygon poly = string_to_poly(value);
      if (!poly.is_convex()) {
        setParamError("expected a convex polygon");
        return false;
      }
      (param == "core_poly" ? m_core : param == "save_poly" ? m_save_given : m_halt_given) = poly;
      return true;
    }
    if (param == "save_dist" || param == "halt_dist") {
      double d = 0;
      if (!setNonNegDoubleOnString(d, value)) {
        setParamError("expected a non-negative distance in meters");
        return false;
      }
      (param == "save_dist" ? m_save_dist : m_halt_dist) = d;
      return true;
    }
    if (param == "max_time") return setNonNegDoubleOnString(m_max_time, value);
    if (param == "max_depth") return setNonNegDoubleOnString(m_max_depth, value);
    if (param == "min_altitude") return setNonNegDoubleOnString(m_min_altitude, value);
    if (param == "trigger_entry_time") return setNonNegDoubleOnString(m_entry_time, value);
    if (param == "trigger_exit_time") return setNonNegDoubleOnString(m_exit_time, value);
    if (param == "trigger_on_poly_entry") return setBooleanOnString(m_trigger_on_entry, value);
    // The guide's save_spd/save_speed and the original's recover_spd/recover_speed.
    if (param == "save_spd" || param == "save_speed" || param == "recover_spd" ||
        param == "recover_speed")
      return setPosDoubleOnString(m_save_speed, value);
    if (param == "draw_save_status") return setBooleanOnString(m_draw_save_status, value);
    if (param == "draw_halt_status") return setBooleanOnString(m_draw_halt_status, value);
    if (param == "visual_hints") return m_hints.set(value);
    if (param == "reset") {
      bool reset = false;
      if (!setBooleanOnString(reset, value)) return false;
      if (reset && !m_breach.empty()) resetToLaunch();
      return true;
    }
    return m_flags.add(param, value).value_or(false);
  }

  // save_dist and halt_dist grow the core polygon; a save buffer wider than the halt
  // buffer is quietly narrowed to it (guide 25.3.1).
  void onSetParamComplete() override {
    if (m_save_dist && m_halt_dist && *m_save_dist > *m_halt_dist) m_save_dist = m_halt_dist;
    m_save = m_save_given;
    m_halt = m_halt_given;
    if ((m_save_dist || m_halt_dist) && !m_core.is_convex()) {
      postEMessage("save_dist and halt_dist need a convex core_poly");
      return;
    }
    if (m_save_dist) m_save = bufferConvexPolygon(m_core, *m_save_dist);
    if (m_halt_dist) m_halt = bufferConvexPolygon(m_core, *m_halt_dist);
    m_polygons_posted = false;
  }

  // The mission clock starts with the helm's first DRIVE iteration (guide 25.2, step 2).
  void onHelmStart() override { m_clock_start = getBufferCurrTime(); }

  IvPFunction* onRunState() override {
    if (!readOwnship()) return nullptr;
    const double now = getBufferCurrTime();
    if (!m_clock_start) m_clock_start = now;
    if (!m_polygons_posted) postPolygons();
    if (m_breach.empty()) checkEnvelope(now);
    if (!m_breach.empty()) {
      postEMessage("OpRegion " + m_breach);
      return nullptr;
    }
    postFlagList(m_flags["runx_flag"]);

    if (!m_save.is_convex()) return nullptr;
    if (m_save.contains(m_osx, m_osy)) {
      m_save_entered = true;
      m_out_of_save_since.reset();
      drawStatus("save", false);
      return nullptr;
    }
    // Recovery starts only after the vehicle has been inside once (guide 25.4).
    if (!m_save_entered) return nullptr;
    if (!m_out_of_save_since) {
      m_out_of_save_since = now;
      postFlagList(m_flags["save_flag"]);
    }
    postFlagList(m_flags["savex_flag"]);
    drawStatus("save", m_draw_save_status);
    return recoveryFunction();
  }

  void onIdleState() override {
    drawStatus("save", false);
    drawStatus("halt", false);
  }

  std::string expandMacros(std::string text) const override {
    if (text.find("$[") == std::string::npos) return text;
    const double now = getBufferCurrTime();
    text = findReplace(text, "$[OSX]", doubleToStringX(m_osx, 2));
    text = findReplace(text, "$[OSY]", doubleToStringX(m_osy, 2));
    text = findReplace(text, "$[CORE_POLY]", m_core.get_spec());
    text = findReplace(text, "$[SAVE_POLY]", m_save.get_spec());
    text = findReplace(text, "$[HALT_POLY]", m_halt.get_spec());
    const double elapsed = m_clock_start ? now - *m_clock_start : 0;
    text = findReplace(text, "$[TIME_LEFT]", left(m_max_time > 0, m_max_time - elapsed));
    text = findReplace(text, "$[DEPTH_LEFT]",
                       left(m_max_depth > 0 && m_depth, m_max_depth - m_depth.value_or(0)));
    text = findReplace(
        text, "$[ALT_LEFT]",
        left(m_min_altitude > 0 && m_altitude, m_altitude.value_or(0) - m_min_altitude));
    auto secs = [&](const std::optional<double>& since) {
      return doubleToStringX(since ? now - *since : 0, 2);
    };
    text = findReplace(text, "$[SECS_IN_HALTED_POLY]", secs(m_in_halt_since));
    text = findReplace(text, "$[SECS_OUT_HALTED_POLY]",
                       m_halt_armed ? secs(m_out_of_halt_since) : std::string("0"));
    text = findReplace(text, "$[SECS_OUT_SAVE_POLY]", secs(m_out_of_save_since));
    for (const auto& [key, poly] : {std::pair<const char*, const XYPolygon*>{"CORE", &m_core},
                                    {"SAVE", &m_save},
                                    {"HALT", &m_halt}})
      text = expandDistances(text, key, *poly);
    return IvPBehavior::expandMacros(text);
  }

 private:
  bool readOwnship() {
    bool okx = false, oky = false, ok = false;
    m_osx = getBufferDoubleVal("NAV_X", okx);
    m_osy = getBufferDoubleVal("NAV_Y", oky);
    if (!okx || !oky) {
      postWMessage("No ownship X/Y info in info_buffer.");
      return false;
    }
    const double heading = getBufferDoubleVal("NAV_HEADING", ok);
    m_heading = ok ? std::optional(heading) : std::nullopt;
    const double speed = getBufferDoubleVal("NAV_SPEED", ok);
    m_speed = ok ? speed : 0;
    const double depth = getBufferDoubleVal("NAV_DEPTH", ok);
    m_depth = ok ? std::optional(depth) : std::nullopt;
    const double altitude = getBufferDoubleVal("NAV_ALTITUDE", ok);
    m_altitude = ok ? std::optional(altitude) : std::nullopt;
    return true;
  }

  // Time, depth, altitude, then the halt polygon: the first breach found is latched and
  // its flags posted, once.
  void checkEnvelope(double now) {
    if (m_max_time > 0 && now - *m_clock_start > m_max_time) {
      breach("max mission time exceeded", "breached_time_flag");
    } else if (m_max_depth > 0 && m_depth && *m_depth > m_max_depth) {
      breach("max depth exceeded", "breached_depth_flag");
    } else if (m_min_altitude > 0 && m_altitude && *m_altitude < m_min_altitude) {
      breach("min altitude exceeded", "breached_altitude_flag");
    } else if (m_halt.is_convex() && haltBreached(now)) {
      breach("halt polygon breached", "breached_poly_flag");
    }
  }

  // The halt polygon counts once the vehicle has been inside it trigger_entry_time
  // (trigger_on_poly_entry), and is breached after trigger_exit_time outside it.
  bool haltBreached(double now) {
    if (m_halt.contains(m_osx, m_osy)) {
      m_out_of_halt_since.reset();
      if (!m_in_halt_since) m_in_halt_since = now;
      if (now - *m_in_halt_since >= m_entry_time) m_halt_armed = true;
      drawStatus("halt", false);
      return false;
    }
    m_in_halt_since.reset();
    if (!m_trigger_on_entry) m_halt_armed = true;
    if (!m_halt_armed) return false;
    if (!m_out_of_halt_since) m_out_of_halt_since = now;
    drawStatus("halt", m_draw_halt_status);
    return now - *m_out_of_halt_since >= m_exit_time;
  }

  void breach(const std::string& what, const std::string& flags) {
    m_breach = what;
    postFlagList(m_flags[flags]);
    postFlags("inactiveflags");
  }

  // `reset = true` after a breach: back to the state at launch, the mission clock with it.
  void resetToLaunch() {
    m_breach.clear();
    m_clock_start = getBufferCurrTime();
    m_halt_armed = false;
    m_in_halt_since.reset();
    m_out_of_halt_since.reset();
    m_save_entered = false;
    m_out_of_save_since.reset();
    clearEMessageState();
  }

  // Heading by eq. 6 toward the save polygon, speed peaked at the save speed (peak and base
  // 0.3 m/s, summit delta 20), coupled 95/5 once the vehicle heads for the polygon, 50/50
  // while it does not (guide 25.4).
  IvPFunction* recoveryFunction() {
    const int ci = m_domain.getIndex("course");
    if (ci < 0 || m_domain.getIndex("speed") < 0) {
      postEMessage("the helm's domain needs course and speed");
      return nullptr;
    }
    const auto c = static_cast<unsigned int>(ci);
    std::vector<double> headings;
    for (unsigned int i = 0; i < m_domain.getVarPoints(c); ++i)
      headings.push_back(m_domain.getVal(c, static_cast<int>(i)));
    ZAIC_Vector crs(m_domain, "course");
    crs.setDomainVals(headings);
    crs.setRangeVals(recoveryHeadingUtilities(m_save, m_osx, m_osy, headings));
    ZAIC_PEAK spd(m_domain, "speed");
    spd.setParams(m_save_speed, 0.3, 0.3, 20, 0, 100);
    IvPFunction* crs_ipf = crs.extractIvPFunction();
    IvPFunction* spd_ipf = spd.extractIvPFunction();
    const bool homing = m_heading && m_save.dist_to_poly(m_osx, m_osy, *m_heading) >= 0;
    OF_Coupler coupler;
    IvPFunction* ipf = coupler.couple(crs_ipf, spd_ipf, homing ? 95 : 50, homing ? 5 : 50);
    if (!ipf) postWMessage("IvP function problems: " + coupler.getWarnings());
    return ipf;
  }

  // The integer macros become fractions within 10 of the limit (guide 25.3.3).
  static std::string left(bool enabled, double value) {
    if (!enabled) return "n/a";
    return std::fabs(value) >= 10 ? intToString(std::llround(value)) : doubleToStringX(value, 2);
  }

  std::string expandDistances(std::string text, const std::string& key,
                              const XYPolygon& poly) const {
    if (text.find("_TO_" + key + "]") == std::string::npos) return text;
    const double dist = poly.size() >= 3 ? boundaryDistance(poly, m_osx, m_osy) : -1;
    const double traj =
        (poly.size() >= 3 && m_heading) ? poly.dist_to_poly(m_osx, m_osy, *m_heading) : -1;
    // ETA at the domain's top speed, as if turned at once toward the nearest boundary.
    const int si = m_domain.getIndex("speed");
    const double top = si < 0 ? 0 : m_domain.getVarHigh(static_cast<unsigned int>(si));
    auto eta = [](double d, double v) {
      return (d < 0 || v <= 0) ? std::string("-1") : doubleToStringX(d / v, 2);
    };
    text = findReplace(text, "$[DIST_TO_" + key + "]", doubleToStringX(dist, 2));
    text = findReplace(text, "$[TRAJ_DIST_TO_" + key + "]", doubleToStringX(traj, 2));
    text = findReplace(text, "$[ETA_TO_" + key + "]", eta(dist, top));
    text = findReplace(text, "$[TRAJ_ETA_TO_" + key + "]", eta(traj, m_speed));
    return text;
  }

  void postPolygons() {
    m_polygons_posted = true;
    for (const auto& [what, poly] : {std::pair<const char*, const XYPolygon*>{"core", &m_core},
                                     {"save", &m_save},
                                     {"halt", &m_halt}}) {
      if (poly->size() < 3) continue;
      XYPolygon shown = *poly;
      m_hints.apply(shown);
      m_hints.apply(shown, std::string(what) + "_");
      shown.set_label(m_us_name + "_opr_" + what);
      postMessage("VIEW_POLYGON", shown.get_spec(2));
    }
  }

  // The small polygon around the vehicle while it is outside the save or halt polygon.
  void drawStatus(const std::string& what, bool draw) {
    bool& drawn = what == "save" ? m_save_status_drawn : m_halt_status_drawn;
    if (!draw && !drawn) return;
    XYPolygon status = buildRadialPoly(m_osx, m_osy, 5, 8);
    m_hints.apply(status);
    m_hints.apply(status, what + "_status_");
    status.set_label(m_us_name + "_opr_" + what + "_status");
    status.set_active(draw);
    postMessage("VIEW_POLYGON", status.get_spec(1));
    drawn = draw;
  }

  XYPolygon m_core, m_save_given, m_halt_given;
  XYPolygon m_save, m_halt;  // as used: given, or grown from the core
  std::optional<double> m_save_dist, m_halt_dist;
  double m_max_time = 0;
  double m_max_depth = 0;
  double m_min_altitude = 0;
  double m_entry_time = 1;
  double m_exit_time = 0.5;
  bool m_trigger_on_entry = true;
  double m_save_speed = 0.8;
  bool m_draw_save_status = true;
  bool m_draw_halt_status = true;
  VisualHints m_hints;
  FlagLists m_flags{{"breached_time_flag", "breached_depth_flag", "breached_altitude_flag",
                     "breached_poly_flag", "save_flag", "savex_flag", "runx_flag"}};

  double m_osx = 0, m_osy = 0, m_speed = 0;
  std::optional<double> m_heading, m_depth, m_altitude;
  std::optional<double> m_clock_start;
  std::string m_breach;  // what was breached; "" while within the envelope
  bool m_halt_armed = false;
  std::optional<double> m_in_halt_since, m_out_of_halt_since;
  bool m_save_entered = false;
  std::optional<double> m_out_of_save_since;
  bool m_polygons_posted = false;
  bool m_save_status_drawn = false;
  bool m_halt_status_drawn = false;
};

}  // namespace

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_OpRegionV24(domain);
}
