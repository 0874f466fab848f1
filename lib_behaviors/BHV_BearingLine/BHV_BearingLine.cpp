// Draws the bearing from ownship toward a fixed point (guide ch. 19, the Echo mission): a
// line over line_pct percent of the way there, and the point itself. It never produces an
// IvP function, so it is never active; it exists to show spawning at a glance.
#include <cmath>
#include <optional>
#include <string>

#include "IvPBehavior.h"
#include "MBUtils.h"
#include "OwnshipPosition.h"
#include "XYFormatUtils.h"
#include "XYSegList.h"

namespace {

class BHV_BearingLine : public IvPBehavior {
 public:
  explicit BHV_BearingLine(IvPDomain domain) : IvPBehavior(domain) {
    IvPBehavior::setParam("name", "bearing_line");
    addInfoVars("NAV_X, NAV_Y");
  }

  bool setParam(std::string param, std::string value) override {
    param = tolower(stripBlankEnds(param));
    value = stripBlankEnds(value);
    if (param == "bearing_point") {
      const XYPoint point = string_to_point(value);
      if (!point.valid()) {
        setParamError("expected x,y");
        return false;
      }
      m_point = point;
      return true;
    }
    if (param == "line_pct") {
      double pct = 0;
      if (!setNonNegDoubleOnString(pct, value) || pct > 100) {
        setParamError("expected a percentage in [0, 100]");
        return false;
      }
      m_line_pct = pct;
      return true;
    }
    if (param == "show_pt") return setBooleanOnString(m_show_pt, value);
    return false;
  }

  IvPFunction* onRunState() override {
    const std::optional<XYPoint> os = ownshipPosition(m_info_buffer);
    if (!os) return nullptr;
    const double f = m_line_pct / 100;
    m_line.clear();
    m_line.add_vertex(os->x(), os->y());
    m_line.add_vertex(os->x() + f * (m_point.x() - os->x()), os->y() + f * (m_point.y() - os->y()));
    postMessage("VIEW_SEGLIST", lineSpec(true));
    postMessage("VIEW_POINT", pointSpec(m_show_pt));
    return nullptr;
  }

  // The original keeps the last line on screen as inactive, so viewers drop it.
  void onIdleState() override { postErasures(); }
  void onCompleteState() override { postErasures(); }

 private:
  void postErasures() {
    postMessage("VIEW_SEGLIST", lineSpec(false));
    postMessage("VIEW_POINT", pointSpec(false));
  }

  // In the original's field order: "pts={...}[,active=false],label=<vehicle>_<behavior>";
  // before any line is drawn just "active=false".
  std::string lineSpec(bool active) const {
    if (m_line.size() == 0) return "active=false";
    return m_line.get_spec_pts(1) + (active ? "" : ",active=false") + ",label=" + m_us_name + "_" +
           m_descriptor;
  }

  // The point labelled with its rounded coordinates, as the original's "x=126.96,y=-44.72,
  // label=127,-45".
  std::string pointSpec(bool active) const {
    const std::string label =
        intToString(std::llround(m_point.x())) + "," + intToString(std::llround(m_point.y()));
    return "x=" + doubleToStringX(m_point.x(), 2) + ",y=" + doubleToStringX(m_point.y(), 2) +
           (active ? "" : ",active=false") + ",label=" + label;
  }

  XYPoint m_point{0, 0};
  double m_line_pct = 50;
  bool m_show_pt = true;
  XYSegList m_line;
};

}  // namespace

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_BearingLine(domain);
}
