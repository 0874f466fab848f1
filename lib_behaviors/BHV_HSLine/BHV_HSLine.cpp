// The heading-speed line: a line drawn from ownship along its heading, as long as the
// distance it covers in time_on_leg seconds at its speed, so an operator sees where the
// vehicle is going and how fast. The guide only names it (the HSLINE variable that Bravo's
// and Kilo's viewer actions set on and off, and that the guide's Alpha log initializes);
// docs/hsline.md says what was inferred. It never produces an IvP function.
#include <cmath>
#include <optional>
#include <string>

#include "GeomUtils.h"
#include "IvPBehavior.h"
#include "MBUtils.h"
#include "OwnshipPosition.h"
#include "VisualHints.h"
#include "XYSegList.h"

namespace {

class BHV_HSLine : public IvPBehavior {
 public:
  explicit BHV_HSLine(IvPDomain domain) : IvPBehavior(domain) {
    IvPBehavior::setParam("name", "hsline");
    addInfoVars("NAV_X, NAV_Y, NAV_HEADING, NAV_SPEED");
  }

  bool setParam(std::string param, std::string value) override {
    param = tolower(stripBlankEnds(param));
    if (param == "time_on_leg") {
      if (setPosDoubleOnString(m_time_on_leg, value)) return true;
      setParamError("expected a positive number of seconds");
      return false;
    }
    if (param == "visual_hints") return m_hints.set(value);
    return false;
  }

  IvPFunction* onRunState() override {
    const std::optional<XYPoint> os = ownshipPosition(m_info_buffer);
    bool ok_hdg = false;
    bool ok_spd = false;
    const double heading = getBufferDoubleVal("NAV_HEADING", ok_hdg);
    const double speed = getBufferDoubleVal("NAV_SPEED", ok_spd);
    if (!os || !ok_hdg || !ok_spd) return nullptr;
    double x = 0;
    double y = 0;
    projectPoint(heading, std::max(0.0, speed) * m_time_on_leg, os->x(), os->y(), x, y);
    m_line.clear();
    m_line.add_vertex(os->x(), os->y());
    m_line.add_vertex(x, y);
    postLine(true);
    return nullptr;
  }

  void onIdleState() override { postLine(false); }
  void onCompleteState() override { postLine(false); }

 private:
  void postLine(bool active) {
    if (m_line.size() == 0) return;  // nothing drawn yet, nothing to erase
    XYSegList line = m_line;
    m_hints.apply(line);
    line.set_label(m_us_name + "_" + m_descriptor);
    line.set_active(active);
    postMessage("VIEW_SEGLIST", line.get_spec(1));
  }

  double m_time_on_leg = 10;
  VisualHints m_hints;
  XYSegList m_line;
};

}  // namespace

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_HSLine(domain);
}
