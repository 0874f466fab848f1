#include "DepthLimitFunction.h"

#include <vector>

#include "BuildUtils.h"
#include "ZAIC_Vector.h"

IvPFunction* buildDepthLimitFunction(const IvPDomain& domain, double limit, double basewidth,
                                     std::string& warnings) {
  const IvPDomain depth_domain = subDomain(domain, "depth");
  if (depth_domain.size() == 0) {
    warnings = "the helm domain has no depth variable";
    return nullptr;
  }
  const double low = depth_domain.getVarLow(0);
  const double step = depth_domain.getVarDelta(0);
  // Above the limit the utility rises by a hair toward it: the deepest depth allowed wins
  // a tie, as the original's decisions show (Delta: MaxDepth 7 m against a ConstantDepth
  // of 50 m that is flat above 30 m gives DESIRED_DEPTH 7, not 0).
  constexpr double kTieBreak = 0.001;
  std::vector<double> depths, utils;
  if (limit > low) {
    depths.push_back(low);
    utils.push_back(100 - kTieBreak);
  }
  depths.push_back(limit);
  utils.push_back(100);
  // A zero width is a step to the next depth of the grid.
  depths.push_back(limit + (basewidth > 0 ? basewidth : (step > 0 ? step : 1)));
  utils.push_back(0);
  ZAIC_Vector zaic(depth_domain, "depth");
  zaic.setDomainVals(depths);
  zaic.setRangeVals(utils);
  IvPFunction* ipf = zaic.extractIvPFunction();
  warnings = zaic.getWarnings();
  return ipf;
}
