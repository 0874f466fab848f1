// Prefers one heading (guide ch. 30); optionally completes once the vehicle is within
// complete_thresh degrees of it.
#pragma once

#include "ConstantValueBehavior.h"

class BHV_ConstantHeading : public ConstantValueBehavior {
 public:
  explicit BHV_ConstantHeading(IvPDomain domain);
  bool setParam(std::string param, std::string value) override;
  IvPFunction* onRunState() override;

 private:
  double m_complete_thresh = -1;  // disabled
};
