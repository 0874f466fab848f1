// Matches a contact's heading and speed (users guide ch. 41): two ZAIC_PEAKs, summits at the
// contact's heading and speed, coupled over course x speed. With pwt_outer_dist set the
// contact must be within that range for the behavior to be active (0: always).
#include <cmath>

#include "BuildUtils.h"
#include "CourseSpeedCoupling.h"
#include "IvPContactBehavior.h"
#include "MBUtils.h"
#include "ZAIC_PEAK.h"

namespace {

class BHV_Shadow : public IvPContactBehavior {
 public:
  explicit BHV_Shadow(IvPDomain domain) : IvPContactBehavior(subDomain(domain, "course,speed")) {}

  bool setParam(std::string param, std::string value) override {
    if (IvPContactBehavior::setParam(param, value)) return true;
    param = tolower(stripBlankEnds(param));
    value = stripBlankEnds(value);
    if (param == "heading_peakwidth") return setNonNegDoubleOnString(m_hdg_peak, value);
    if (param == "heading_basewidth") return setNonNegDoubleOnString(m_hdg_base, value);
    if (param == "speed_peakwidth") return setNonNegDoubleOnString(m_spd_peak, value);
    if (param == "speed_basewidth") return setNonNegDoubleOnString(m_spd_base, value);
    if (param == "pwt_outer_dist" || param == "max_range")
      return setNonNegDoubleOnString(m_pwt_outer, value);
    return false;
  }

  IvPFunction* onRunState() override {
    if (!updatePlatformInfo()) return nullptr;
    const bool relevant = m_pwt_outer <= 0 || m_rel.range <= m_pwt_outer;
    postMessage("SHADOW_CONTACT_X", std::round(m_cn.x * 100) / 100);
    postMessage("SHADOW_CONTACT_Y", std::round(m_cn.y * 100) / 100);
    postMessage("SHADOW_CONTACT_SPEED", std::round(m_cn.speed * 100) / 100);
    postMessage("SHADOW_CONTACT_HEADING", std::round(m_cn.heading * 100) / 100);
    postMessage("SHADOW_CONTACT_RELEVANCE", relevant ? 1.0 : 0.0);
    applyPriorityFraction(relevant ? 1 : 0);
    postBearingLine(relevant ? 1 : 0);
    postRunXFlags();
    if (!relevant) return nullptr;
    ZAIC_PEAK crs(subDomain(m_domain, "course"), "course");
    crs.setParams(m_cn.heading, m_hdg_peak, m_hdg_base, 50, 0, 100);
    crs.setValueWrap(true);
    ZAIC_PEAK spd(subDomain(m_domain, "speed"), "speed");
    spd.setParams(m_cn.speed, m_spd_peak, m_spd_base, 50, 0, 100);
    std::string warnings;
    IvPFunction* ipf = coupleCourseSpeed(crs, spd, 50, warnings);
    if (!ipf) postWMessage("ZAIC problems: " + warnings);
    return ipf;
  }

 private:
  double m_hdg_peak = 20;
  double m_hdg_base = 160;
  double m_spd_peak = 0.1;
  double m_spd_base = 2.0;
  double m_pwt_outer = 0;
};

}  // namespace

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_Shadow(domain);
}
