// Runs a vehicle back and forth on one leg, p1 to p2 and back, turning around a circle of
// turn_rad beyond each end (a keyhole turn) to come back onto the line, with flags at a
// point part way along each leg (mid_pct, mid_flag) and at each leg's end (leg_flag). The
// guide only names the behavior (the FixedTurn chapter runs inside a LegRun's pause, set
// off by such a mid-leg flag); docs/legrun.md says what was inferred. An idle spell
// (the pause) keeps its place: running again, it carries on where it was.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "AngleUtils.h"
#include "FlagLists.h"
#include "HeadingSpeedFunction.h"
#include "IvPBehavior.h"
#include "LegPath.h"
#include "MBUtils.h"
#include "OwnshipPosition.h"
#include "TrackLine.h"
#include "VisualHints.h"
#include "XYFormatUtils.h"
#include "XYSegList.h"

namespace {

class BHV_LegRun : public IvPBehavior {
 public:
  explicit BHV_LegRun(IvPDomain domain) : IvPBehavior(domain) {
    IvPBehavior::setParam("name", "legrun");
    addInfoVars("NAV_X, NAV_Y");
  }

  bool setParam(std::string param, std::string value) override {
    param = tolower(stripBlankEnds(param));
    value = stripBlankEnds(value);
    if (param == "p1" || param == "vx1" || param == "p2" || param == "vx2") {
      const XYPoint point = string_to_point(value);
      if (!point.valid()) {
        setParamError("expected x,y");
        return false;
      }
      (param.back() == '1' ? m_p1 : m_p2) = point;
      return true;
    }
    if (param == "speed") return setNonNegDoubleOnString(m_speed, value);
    if (param == "turn_rad") return setNonNegDoubleOnString(m_turn_rad, value);
    if (param == "turn_dir" || param == "turn1_dir" || param == "turn2_dir") {
      const std::string dir = tolower(value);
      if (dir != "port" && dir != "star") return false;
      if (param != "turn2_dir") m_turn1_star = dir == "star";
      if (param != "turn1_dir") m_turn2_star = dir == "star";
      return true;
    }
    if (param == "capture_radius") return setPosDoubleOnString(m_capture_radius, value);
    if (param == "lead") return setPosDoubleOnString(m_lead, value);
    if (param == "repeat") return setIntOnString(m_repeat, value) && m_repeat >= 0;
    if (param == "mid_pct") {
      double pct = 0;
      if (!setNonNegDoubleOnString(pct, value) || pct > 100) {
        setParamError("expected a percentage in [0, 100]");
        return false;
      }
      m_mid_pct = pct;
      return true;
    }
    if (param == "visual_hints") return m_hints.set(value);
    return m_flags.add(param, value).value_or(false);
  }

  void onSetParamComplete() override { postLeg(true); }
  void onIdleState() override { postNextPoint(false); }
  void onCompleteState() override {
    postLeg(false);
    postNextPoint(false);
  }

  IvPFunction* onRunState() override {
    if (!m_p1 || !m_p2) {
      postEMessage("p1 and p2, the ends of the leg, must both be given");
      return nullptr;
    }
    const std::optional<XYPoint> os = ownshipPosition(
        m_info_buffer, [this](const std::string& warning) { postWMessage(warning); });
    if (!os) return nullptr;
    if (!advance(os->x(), os->y())) return nullptr;
    const XYPoint target = steerPoint(os->x(), os->y());
    postNextPoint(true);
    std::string warnings;
    IvPFunction* ipf = headingSpeedFunction(
        m_domain, relAng(os->x(), os->y(), target.x(), target.y()), m_speed, warnings);
    if (!ipf) postWMessage("ZAIC problems: " + warnings);
    return ipf;
  }

  std::string expandMacros(std::string text) const override {
    text = findReplace(text, "$[LEGS]", intToString(m_legs_done));
    text = findReplace(text, "$[LAPS]", intToString(m_legs_done / 2));
    return IvPBehavior::expandMacros(text);
  }

 private:
  // The leg under way runs from legStart() to legEnd(); even legs go p1 -> p2.
  const XYPoint& legStart() const { return m_legs_done % 2 == 0 ? *m_p1 : *m_p2; }
  const XYPoint& legEnd() const { return m_legs_done % 2 == 0 ? *m_p2 : *m_p1; }

  // Moves on past every point reached; false once the last lap is done (completed).
  bool advance(double x, double y) {
    if (!m_started) {
      // First the start of the first leg.
      if (std::hypot(x - m_p1->x(), y - m_p1->y()) > m_capture_radius) return true;
      m_started = true;
      m_mid_posted = false;
    }
    if (!m_turn.empty()) {
      const XYPoint& next = m_turn[m_turn_index];
      // A turn point counts within half the turn's radius, so small turns stay turns.
      if (std::hypot(x - next.x(), y - next.y()) <= std::min(m_capture_radius, m_turn_rad / 2) &&
          ++m_turn_index >= m_turn.size())
        m_turn.clear();
      return true;
    }
    const double fraction = legFraction(legStart(), legEnd(), x, y);
    if (!m_mid_posted && fraction * 100 >= m_mid_pct) {
      m_mid_posted = true;
      postFlagList(m_flags["mid_flag"]);
    }
    const bool arrived = std::hypot(x - legEnd().x(), y - legEnd().y()) <= m_capture_radius;
    if (!arrived && fraction < 1) return true;
    // The leg is done at its end, or once past it (a wide approach).
    const XYPoint end = legEnd();
    const XYPoint start = legStart();
    ++m_legs_done;
    m_mid_posted = false;
    postFlagList(m_flags["leg_flag"]);
    if (m_legs_done >= 2 * (m_repeat + 1)) {
      setComplete();
      return false;
    }
    const bool star = m_legs_done % 2 == 1 ? m_turn2_star : m_turn1_star;
    m_turn = keyholeTurn(start, end, m_turn_rad, star);
    m_turn_index = 0;
    return true;
  }

  XYPoint steerPoint(double x, double y) const {
    if (!m_started) return *m_p1;
    if (!m_turn.empty()) return m_turn[m_turn_index];
    if (m_lead > 0) return trackLinePoint(legStart(), legEnd(), x, y, m_lead, -1);
    return legEnd();
  }

  void postLeg(bool active) {
    if (!m_p1 || !m_p2) return;
    XYSegList leg;
    leg.add_vertex(*m_p1);
    leg.add_vertex(*m_p2);
    m_hints.apply(leg);
    leg.set_label(m_us_name + "_" + m_descriptor);
    leg.set_active(active);
    postMessage("VIEW_SEGLIST", leg.get_spec());
  }

  void postNextPoint(bool active) {
    if (!m_p1 || !m_p2) return;
    XYPoint next = !m_started ? *m_p1 : (!m_turn.empty() ? m_turn[m_turn_index] : legEnd());
    m_hints.apply(next, "nextpt_");
    next.set_label(m_us_name + "'s next point");
    next.set_active(active);
    postMessage("VIEW_POINT", next.get_spec());
  }

  std::optional<XYPoint> m_p1, m_p2;
  double m_speed = 1;
  double m_turn_rad = 0;
  bool m_turn1_star = true;  // the turn at p1
  bool m_turn2_star = true;  // the turn at p2
  double m_capture_radius = 5;
  double m_lead = -1;
  int m_repeat = 0;
  double m_mid_pct = 50;
  FlagLists m_flags{{"mid_flag", "leg_flag"}};
  VisualHints m_hints;

  bool m_started = false;
  int m_legs_done = 0;
  bool m_mid_posted = false;
  std::vector<XYPoint> m_turn;  // the end turn under way
  size_t m_turn_index = 0;
};

}  // namespace

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_LegRun(domain);
}
