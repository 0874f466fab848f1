#include "BHV_ConstantHeading.h"

#include <cmath>

#include "MBUtils.h"

BHV_ConstantHeading::BHV_ConstantHeading(IvPDomain domain)
    : ConstantValueBehavior(domain, ConstantValueSpec{"course", "heading", "NAV_HEADING",
                                                      "heading_mismatch_var", 10, 170, 25, true}) {
  IvPBehavior::setParam("name", "const_hdg");
}

bool BHV_ConstantHeading::setParam(std::string param, std::string value) {
  if (tolower(stripBlankEnds(param)) == "complete_thresh")
    return setDoubleOnString(m_complete_thresh, value);
  return ConstantValueBehavior::setParam(param, value);
}

IvPFunction* BHV_ConstantHeading::onRunState() {
  if (m_complete_thresh > 0) {
    const auto delta = mismatch();
    if (delta && std::fabs(*delta) < m_complete_thresh) {
      setComplete();
      return nullptr;
    }
  }
  return ConstantValueBehavior::onRunState();
}

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_ConstantHeading(domain);
}
