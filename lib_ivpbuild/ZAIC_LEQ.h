// Maximum utility for values less than or equal to the summit (guide ch. 10.2).
#pragma once

#include "ZAIC_Threshold.h"

// f(x) = maxutil for x <= summit; a ramp falling to minutil over (summit, summit+basewidth];
// minutil beyond. The ramp descends as the guide's worked example (4) shows; its general
// formula (3) has the ramp rising, a misprint.
class ZAIC_LEQ : public ZAIC_Threshold {
 public:
  ZAIC_LEQ(IvPDomain domain, std::string varname) : ZAIC_Threshold(domain, varname) {}

 protected:
  double utility(double x) const override;
};
