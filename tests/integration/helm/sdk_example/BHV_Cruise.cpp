// The docs/helm.md example: prefers one speed, built with a ZAIC_PEAK; posts its position
// as a VIEW_POINT to show the geometry headers are part of the SDK.
#include "BuildUtils.h"
#include "IvPBehavior.h"
#include "MBUtils.h"
#include "XYPoint.h"
#include "ZAIC_PEAK.h"

class BHV_Cruise : public IvPBehavior {
 public:
  explicit BHV_Cruise(IvPDomain d) : IvPBehavior(d) {
    IvPBehavior::setParam("name", "cruise");
    m_domain = subDomain(m_domain, "speed");
    addInfoVars("NAV_SPEED");
  }
  bool setParam(std::string param, std::string value) override {
    if (tolower(param) == "speed") return setPosDoubleOnString(m_speed, value);
    return false;
  }
  IvPFunction* onRunState() override {
    bool okx = false;
    bool oky = false;
    const XYPoint here(getBufferDoubleVal("NAV_X", okx), getBufferDoubleVal("NAV_Y", oky));
    if (okx && oky) postMessage("VIEW_POINT", here.get_spec());
    ZAIC_PEAK zaic(m_domain, "speed");
    zaic.setSummit(m_speed);
    zaic.setBaseWidth(0.5);
    return zaic.extractIvPFunction();
  }

 private:
  double m_speed = 1;
};

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_Cruise(domain);
}
