#include "DepthLimitFunction.h"

#include "BuildUtils.h"
#include "ZAIC_LEQ.h"

IvPFunction* buildDepthLimitFunction(const IvPDomain& domain, double limit, double basewidth,
                                     std::string& warnings) {
  const IvPDomain depth_domain = subDomain(domain, "depth");
  if (depth_domain.size() == 0) {
    warnings = "the helm domain has no depth variable";
    return nullptr;
  }
  ZAIC_LEQ zaic(depth_domain, "depth");
  zaic.setSummit(limit);
  zaic.setBaseWidth(basewidth);
  IvPFunction* ipf = zaic.extractIvPFunction();
  warnings = zaic.getWarnings();
  return ipf;
}
