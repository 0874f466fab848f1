// The zig-zag manoeuvre of shake-out tests: legs zig_angle degrees to either side of a stem
// heading, alternating starboard and port, each leg ending once the heading is within
// hdg_thresh of it; a zig is one leg, a zag two. The guide only names the behavior: its
// parameters, flags and macros are those of the BHV_ZigZag block, flag list and macro list
// that ch. 44 carries over (docs/zigzag.md says what was inferred from them).
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "AngleUtils.h"
#include "FlagLists.h"
#include "GeomUtils.h"
#include "HeadingSpeedFunction.h"
#include "IvPBehavior.h"
#include "MBUtils.h"
#include "OwnshipPosition.h"
#include "VisualHints.h"
#include "XYSegList.h"

namespace {

class BHV_ZigZag : public IvPBehavior {
 public:
  explicit BHV_ZigZag(IvPDomain domain) : IvPBehavior(domain) {
    IvPBehavior::setParam("name", "zigzag");
    addInfoVars("NAV_X, NAV_Y, NAV_HEADING, NAV_SPEED");
  }

  bool setParam(std::string param, std::string value) override {
    param = tolower(stripBlankEnds(param));
    value = stripBlankEnds(value);
    if (param == "speed") return setNonNegDoubleOnString(m_speed, value);
    if (param == "stem_hdg") {
      double hdg = 0;
      if (!setDoubleOnString(hdg, value)) return false;
      m_stem_hdg = angle360(hdg);
      return true;
    }
    if (param == "stem_on_active") return setBooleanOnString(m_stem_on_active, value);
    if (param == "zig_first") {
      const std::string side = tolower(value);
      if (side != "star" && side != "port") return false;
      m_star_first = side == "star";
      return true;
    }
    if (param == "zig_angle") return setPosDoubleOnString(m_zig_angle, value);
    if (param == "zig_angle_fierce") return setNonNegDoubleOnString(m_fierce_angle, value);
    if (param == "fierce_zigging") return setBooleanOnString(m_fierce, value);
    if (param == "max_zig_zags") return setIntOnString(m_max_zags, value) && m_max_zags >= 0;
    if (param == "max_stem_odo") return setNonNegDoubleOnString(m_max_stem_odo, value);
    if (param == "hdg_thresh") return setPosDoubleOnString(m_hdg_thresh, value);
    if (param == "visual_hints") return m_hints.set(value);
    return m_flags.add(param, value).value_or(false);
  }

  void onIdleToRunState() override { m_active = false; }
  void onIdleState() override { eraseLines(); }
  void onCompleteState() override { eraseLines(); }

  IvPFunction* onRunState() override {
    const std::optional<XYPoint> os = ownshipPosition(m_info_buffer);
    bool ok_h = false;
    bool ok_s = false;
    const double heading = getBufferDoubleVal("NAV_HEADING", ok_h);
    const double speed = getBufferDoubleVal("NAV_SPEED", ok_s);
    if (!os || !ok_h) {
      postWMessage("No ownship position or heading in info_buffer.");
      return nullptr;
    }
    m_osx = os->x();
    m_osy = os->y();
    m_os_speed = ok_s ? speed : 0;
    if (!m_active) activate(heading);
    track();

    // A leg is done once the heading is within hdg_thresh of the leg's set heading.
    if (std::fabs(angle180(heading - setHeading())) <= m_hdg_thresh) {
      finishLeg();
      if (m_max_zags > 0 && m_zags >= m_max_zags) return finish();
      startLeg(!m_star);
    }
    if (m_max_stem_odo > 0 && stemOdo() >= m_max_stem_odo) return finish();

    postLines();
    std::string warnings;
    IvPFunction* ipf = headingSpeedFunction(m_domain, requestedHeading(), m_speed, warnings);
    if (!ipf) postWMessage("ZAIC problems: " + warnings);
    return ipf;
  }

  std::string expandMacros(std::string text) const override {
    if (text.find("$[") == std::string::npos) return text;
    auto num = [](double v) { return doubleToStringX(v, 2); };
    text = findReplace(text, "$[ODO]", num(m_odo));
    text = findReplace(text, "$[ZIG_ODO]", num(m_zig_odo));
    text = findReplace(text, "$[ZAG_ODO]", num(m_zag_odo));
    text = findReplace(text, "$[STEM_DIST]", num(stemDist()));
    text = findReplace(text, "$[STEM_ODO]", num(stemOdo()));
    text = findReplace(text, "$[STEM_HDG]", num(m_active_stem));
    text = findReplace(text, "$[ZIGS]", intToString(m_zigs));
    text = findReplace(text, "$[ZAGS]", intToString(m_zags));
    text = findReplace(text, "$[ZIGS_EVER]", intToString(m_zigs_ever));
    text = findReplace(text, "$[ZAGS_EVER]", intToString(m_zags_ever));
    text = findReplace(text, "$[ZIG_START_SPD]", num(m_zig_start_spd));
    text = findReplace(text, "$[ZIG_MIN_SPD]", num(m_zig_min_spd));
    text = findReplace(text, "$[ZIG_SPD_DELTA]", num(m_os_speed - m_zig_start_spd));
    // The legs and zags left, the current one included (zero when unlimited).
    const int zags_togo = m_max_zags > 0 ? m_max_zags - m_zags : 0;
    const int zigs_togo = m_max_zags > 0 ? 2 * m_max_zags - m_zigs : 0;
    text = findReplace(text, "$[ZIGS_TOGO]", intToString(zigs_togo));
    text = findReplace(text, "$[ZAGS_TOGO]", intToString(zags_togo));
    return IvPBehavior::expandMacros(text);
  }

 private:
  // A new activation: the stem starts here, on stem_hdg, or on the present heading with
  // stem_on_active (or when no stem_hdg is given).
  void activate(double heading) {
    m_active = true;
    m_active_stem = (m_stem_on_active || !m_stem_hdg) ? heading : *m_stem_hdg;
    m_stem_x = m_osx;
    m_stem_y = m_osy;
    m_last_x = m_osx;
    m_last_y = m_osy;
    m_odo = 0;
    m_zag_odo = 0;
    m_zigs = 0;
    m_zags = 0;
    startLeg(m_star_first);
  }

  void startLeg(bool star) {
    m_star = star;
    m_zig_odo = 0;
    m_zig_start_spd = m_os_speed;
    m_zig_min_spd = m_os_speed;
    postFlagList(m_flags[star ? "starflag" : "portflag"]);
  }

  void finishLeg() {
    ++m_zigs;
    ++m_zigs_ever;
    postFlagList(m_flags["zigflag"]);
    postFlagList(m_flags[m_star ? "starflagx" : "portflagx"]);
    if (m_zigs % 2 != 0) return;
    ++m_zags;
    ++m_zags_ever;
    postFlagList(m_flags["zagflag"]);
    m_zag_odo = 0;
  }

  IvPFunction* finish() {
    setComplete();
    m_active = false;
    return nullptr;
  }

  void track() {
    const double step = std::hypot(m_osx - m_last_x, m_osy - m_last_y);
    m_odo += step;
    m_zig_odo += step;
    m_zag_odo += step;
    m_last_x = m_osx;
    m_last_y = m_osy;
    m_zig_min_spd = std::min(m_zig_min_spd, m_os_speed);
  }

  double setHeading() const { return angle360(m_active_stem + (m_star ? 1 : -1) * m_zig_angle); }
  // With fierce_zigging the helm is asked for zig_angle_fierce degrees more, to turn harder.
  double requestedHeading() const {
    const double extra = m_fierce ? m_fierce_angle : 0;
    return angle360(setHeading() + (m_star ? 1 : -1) * extra);
  }
  // Ownship along and across the stem line from where it began.
  double stemOdo() const {
    const double a = degToRadians(m_active_stem);
    return (m_osx - m_stem_x) * std::sin(a) + (m_osy - m_stem_y) * std::cos(a);
  }
  double stemDist() const {
    const double a = degToRadians(m_active_stem);
    return std::fabs((m_osx - m_stem_x) * std::cos(a) - (m_osy - m_stem_y) * std::sin(a));
  }

  void postLines() {
    postLine("set", setHeading(), m_hints.get("draw_set_hdg") == "true");
    postLine("req", requestedHeading(), m_hints.get("draw_req_hdg") == "true");
  }
  void postLine(const std::string& what, double heading, bool draw) {
    if (!draw) return;
    double x = 0;
    double y = 0;
    projectPoint(heading, 20, m_osx, m_osy, x, y);
    XYSegList line;
    line.add_vertex(m_osx, m_osy);
    line.add_vertex(x, y);
    m_hints.apply(line);
    line.set_label(m_us_name + "_zig_" + what);
    postMessage("VIEW_SEGLIST", line.get_spec(1));
    m_drawn = true;
  }
  void eraseLines() {
    if (!m_drawn) return;
    for (const char* what : {"set", "req"})
      postMessage("VIEW_SEGLIST", "pts={},label=" + m_us_name + "_zig_" + what + ",active=false");
    m_drawn = false;
  }

  double m_speed = 1;
  std::optional<double> m_stem_hdg;
  bool m_stem_on_active = false;
  bool m_star_first = true;
  double m_zig_angle = 45;
  double m_fierce_angle = 0;
  bool m_fierce = false;
  int m_max_zags = 0;  // 0: no limit
  double m_max_stem_odo = -1;
  double m_hdg_thresh = 2;
  VisualHints m_hints;
  FlagLists m_flags{{"zigflag", "zagflag", "starflag", "portflag", "starflagx", "portflagx"}};

  bool m_active = false;
  bool m_star = true;
  double m_active_stem = 0;
  double m_stem_x = 0, m_stem_y = 0;
  double m_osx = 0, m_osy = 0, m_os_speed = 0;
  double m_last_x = 0, m_last_y = 0;
  double m_odo = 0, m_zig_odo = 0, m_zag_odo = 0;
  double m_zig_start_spd = 0, m_zig_min_spd = 0;
  int m_zigs = 0, m_zags = 0, m_zigs_ever = 0, m_zags_ever = 0;
  bool m_drawn = false;
};

}  // namespace

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_ZigZag(domain);
}
