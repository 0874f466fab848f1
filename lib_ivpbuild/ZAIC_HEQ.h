// Maximum utility for values greater than or equal to the summit (guide ch. 10.2.5).
#pragma once

#include "ZAIC_Threshold.h"

// The mirror of ZAIC_LEQ: f(x) = maxutil for x >= summit; a ramp rising from minutil over
// [summit-basewidth, summit); minutil below.
class ZAIC_HEQ : public ZAIC_Threshold {
 public:
  ZAIC_HEQ(IvPDomain domain, std::string varname) : ZAIC_Threshold(domain, varname) {}

 protected:
  double utility(double x) const override;
};
