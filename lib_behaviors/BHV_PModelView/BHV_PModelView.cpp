// BHV_PModelView: a view-only behavior the Bo-Alpha mission runs (named, not documented, by
// the guide). The original draws its platform model's near path as a VIEW_SEGLR each
// iteration and never makes an IvP function. Ours draws ownship's recent track, ending at
// ownship, with a ray along its heading, in the original's style ("label=<vname>_seglr,
// vertex_color=lime_green,vertex_size=2,ray_len=20,head_size=1"); see docs/pmodelview.md.
#include <cmath>
#include <deque>

#include "IvPBehavior.h"
#include "MBUtils.h"
#include "XYSeglr.h"

namespace {

class BHV_PModelView : public IvPBehavior {
 public:
  explicit BHV_PModelView(IvPDomain domain) : IvPBehavior(domain) {
    addInfoVars("NAV_X, NAV_Y, NAV_HEADING");
  }

  bool setParam(std::string param, std::string value) override {
    if (IvPBehavior::setParam(param, value)) return true;
    param = tolower(stripBlankEnds(param));
    if (param == "points") {
      unsigned int n = 0;
      if (!setUIntOnString(n, value) || n < 2) return false;
      m_points = n;
      return true;
    }
    if (param == "spacing") return setPosDoubleOnString(m_spacing, value);
    return false;
  }

  IvPFunction* onRunState() override {
    bool okx = false, oky = false, okh = false;
    const double x = getBufferDoubleVal("NAV_X", okx);
    const double y = getBufferDoubleVal("NAV_Y", oky);
    const double heading = getBufferDoubleVal("NAV_HEADING", okh);
    if (!okx || !oky || !okh) return nullptr;
    // A point every `spacing` metres, so a slow or stopped vehicle keeps its recent shape.
    if (m_track.empty() ||
        std::hypot(x - m_track.back().first, y - m_track.back().second) >= m_spacing)
      m_track.emplace_back(x, y);
    while (m_track.size() > m_points) m_track.pop_front();
    XYSeglr seglr(heading);
    for (const auto& [px, py] : m_track) seglr.add_vertex(px, py);
    seglr.set_ray_len(20);
    seglr.set_head_size(1);
    seglr.set_label(m_us_name + "_seglr");
    seglr.set_vertex_color("lime_green");
    seglr.set_vertex_size(2);
    postMessage("VIEW_SEGLR", seglr.get_spec(1));
    m_shown = true;
    return nullptr;
  }

  void onIdleState() override {
    if (!m_shown) return;
    m_shown = false;
    m_track.clear();
    XYSeglr gone(0);
    gone.add_vertex(0, 0);
    gone.set_label(m_us_name + "_seglr");
    gone.set_active(false);
    postMessage("VIEW_SEGLR", gone.get_spec(1));
  }

 private:
  unsigned int m_points = 13;
  double m_spacing = 0.2;
  std::deque<std::pair<double, double>> m_track;
  bool m_shown = false;
};

}  // namespace

extern "C" IvPBehavior* createBehavior(std::string, IvPDomain domain) {
  return new BHV_PModelView(domain);
}
