// Scheduled turns for shake-out tests (guide ch. 44): while running it keeps asking for a
// heading mod_hdg degrees beyond the current one, to port or starboard, until the vehicle
// has turned `fix` degrees (or the turn's timeout passes); then it posts the turn's flags
// and its endflags. Each later spell of running executes the next turn of the schedule.
#include <cmath>
#include <optional>
#include <string>

#include "AngleUtils.h"
#include "HeadingSpeedFunction.h"
#include "IvPBehavior.h"
#include "MBUtils.h"
#include "OwnshipPosition.h"
#include "TurnProgress.h"
#include "TurnSchedule.h"

namespace {

class BHV_FixedTurn : public IvPBehavior {
 public:
  explicit BHV_FixedTurn(IvPDomain domain) : IvPBehavior(domain) {
    IvPBehavior::setParam("name", "fixed_turn");
    addInfoVars("NAV_HEADING, NAV_X, NAV_Y");
  }

  bool setParam(std::string param, std::string value) override {
    param = tolower(stripBlankEnds(param));
    value = stripBlankEnds(value);
    if (param == "fix_turn") return setNonNegDoubleOnString(m_defaults.fix, value);
    if (param == "mod_hdg") return setPosDoubleOnString(m_defaults.mod_hdg, value);
    if (param == "speed") return setNonNegDoubleOnString(m_defaults.speed, value);
    if (param == "timeout") {
      if (tolower(value) == "-1") {
        m_defaults.timeout = -1;
        return true;
      }
      return setPosDoubleOnString(m_defaults.timeout, value);
    }
    if (param == "turn_dir") {
      const std::string dir = tolower(value);
      if (dir != "port" && dir != "star" && dir != "starboard") return false;
      m_defaults.port = dir == "port";
      return true;
    }
    if (param == "turn_delay") return setNonNegDoubleOnString(m_turn_delay, value);
    if (param == "stale_nav_thresh") return setPosDoubleOnString(m_stale_nav_thresh, value);
    if (param == "radius_rep_var") return setNonWhiteVarOnString(m_radius_var, value);
    if (param == "schedule_repeat") {
      int repeat = 0;
      if (!setIntOnString(repeat, value) || repeat < 0) return false;
      m_schedule.setRepeat(repeat);
      return true;
    }
    if (param == "turn_spec") {
      std::string why;
      if (m_schedule.addSpec(value, why)) return true;
      setParamError(why);
      return false;
    }
    if (param == "visual_hints") return true;  // nothing is drawn (guide 44.4 lists it)
    return false;
  }

  // A turn cut short by an idle spell starts over when the behavior runs again.
  void onIdleToRunState() override { m_restart = true; }

  IvPFunction* onRunState() override {
    bool ok = false;
    const double heading = getBufferDoubleVal("NAV_HEADING", ok);
    if (!ok) {
      postWMessage("No ownship heading (NAV_HEADING) in info_buffer.");
      return nullptr;
    }
    const double age = getBufferTimeVal("NAV_HEADING");
    if (m_stale_nav_thresh > 0 && age > m_stale_nav_thresh)
      postWMessage("Stale ownship heading: " + doubleToStringX(age, 1) + " s old");
    const double now = getBufferCurrTime();
    if (!m_turn && !nextTurn()) return nullptr;
    if (m_restart) {
      m_restart = false;
      m_started = now;
      m_start_heading = heading;
      m_progress = TurnProgress(m_turn->port);
    }

    const std::optional<XYPoint> os = ownshipPosition(m_info_buffer);
    const double elapsed = now - m_started;
    const bool delaying = elapsed < m_turn_delay;
    if (!delaying)
      m_progress.update(heading, os ? std::optional(os->x()) : std::nullopt,
                        os ? std::optional(os->y()) : std::nullopt);
    const bool timed_out = m_turn->timeout > 0 && elapsed > m_turn->timeout;
    if (timed_out || (!delaying && m_progress.degrees() >= m_turn->fix)) {
      finishTurn();
      return nullptr;
    }
    // Held straight during turn_delay, then always mod_hdg beyond the present heading.
    const double set_point =
        delaying ? m_start_heading
                 : angle360(heading + (m_turn->port ? -m_turn->mod_hdg : m_turn->mod_hdg));
    std::string warnings;
    IvPFunction* ipf = headingSpeedFunction(m_domain, set_point, m_turn->speed, warnings);
    if (!ipf) postWMessage("ZAIC problems: " + warnings);
    return ipf;
  }

 private:
  bool nextTurn() {
    m_turn = m_schedule.next(m_defaults);
    m_restart = true;
    if (m_turn) return true;
    if (!m_exhausted_said) postWMessage("The turn schedule is done: no more turns.");
    m_exhausted_said = true;
    return false;
  }

  void finishTurn() {
    postFlagList(m_turn->flags);
    if (const auto r = m_progress.radius(); r && !m_radius_var.empty())
      postMessage(m_radius_var, std::round(*r * 100) / 100);
    m_turn.reset();
    setComplete();
  }

  TurnDefaults m_defaults;
  TurnSchedule m_schedule;
  double m_turn_delay = 0;
  double m_stale_nav_thresh = -1;
  std::string m_radius_var;

  std::optional<Turn> m_turn;  // the turn under way
  bool m_restart = true;       // (re)start m_turn at the next run
  TurnProgress m_progress;
  double m_started = 0;
  double m_start_heading = 0;
  bool m_exhausted_said = false;
};

}  // namespace

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_FixedTurn(domain);
}
