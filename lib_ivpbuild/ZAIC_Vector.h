// A one-variable function through explicit (domain value, utility) pairs (guide ch. 10.3).
#pragma once

#include <string>
#include <vector>

#include "IvPFunction.h"
#include "ZAIC_Base.h"

// Linear interpolation between consecutive pairs (sorted by domain value), held constant
// beyond the first and last pair; pairs outside the domain still shape the slope at its
// edge. The two vectors must have equal, non-zero length, finite values and no repeated
// domain value, or extraction fails (fatally, with a warning).
class ZAIC_Vector : public ZAIC_Base {
 public:
  ZAIC_Vector(IvPDomain domain, std::string varname) : ZAIC_Base(domain, varname) {}

  void setDomainVals(const std::vector<double>& vals) { m_dvals = vals; }
  void setRangeVals(const std::vector<double>& vals) { m_rvals = vals; }

  // New function (caller owns it); null on a fatal error.
  IvPFunction* extractIvPFunction();

 private:
  std::vector<double> m_dvals;
  std::vector<double> m_rvals;
};
