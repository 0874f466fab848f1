// A speed ceiling. The guide only names BHV_MaxSpeed; it is built as the speed counterpart
// of BHV_MaxDepth (ch. 32): every speed up to max_speed is fine, faster ones lose utility
// over `tolerance` m/s, and speed_slack_var reports how far below the ceiling the vehicle
// is. docs/maxspeed.md says what was inferred.
#include <string>

#include "BuildUtils.h"
#include "IvPBehavior.h"
#include "MBUtils.h"
#include "ZAIC_LEQ.h"

namespace {

class BHV_MaxSpeed : public IvPBehavior {
 public:
  explicit BHV_MaxSpeed(IvPDomain domain) : IvPBehavior(domain) {
    IvPBehavior::setParam("name", "max_speed");
    m_domain = subDomain(m_domain, "speed");
    addInfoVars("NAV_SPEED");
  }

  bool setParam(std::string param, std::string value) override {
    param = tolower(stripBlankEnds(param));
    if (param == "max_speed") {
      if (setNonNegDoubleOnString(m_max_speed, value)) return true;
      setParamError("expected a non-negative speed in m/s");
      return false;
    }
    if (param == "tolerance" || param == "basewidth") {  // as BHV_MaxDepth's two names
      if (setNonNegDoubleOnString(m_tolerance, value)) return true;
      setParamError("expected a non-negative width in m/s");
      return false;
    }
    if (param == "speed_slack_var")
      return setNonWhiteVarOnString(m_slack_var, stripBlankEnds(value));
    return false;
  }

  IvPFunction* onRunState() override {
    if (m_max_speed < 0) {
      postEMessage("max_speed is not set");
      return nullptr;
    }
    bool ok = false;
    const double speed = getBufferDoubleVal("NAV_SPEED", ok);
    if (ok && !m_slack_var.empty()) postMessage(m_slack_var, m_max_speed - speed);
    ZAIC_LEQ zaic(m_domain, "speed");
    zaic.setSummit(m_max_speed);
    zaic.setBaseWidth(m_tolerance);
    IvPFunction* ipf = zaic.extractIvPFunction();
    if (!ipf) postWMessage("ZAIC problems: " + zaic.getWarnings());
    return ipf;
  }

 private:
  double m_max_speed = -1;  // unset
  double m_tolerance = 0;
  std::string m_slack_var;
};

}  // namespace

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_MaxSpeed(domain);
}
