// f(x, y) = range * exp(-((x-xcent)^2 + (y-ycent)^2) / (2 sigma^2)): the guide's example AOF
// (Listings 11.4-11.5), used throughout ch. 11-12 to measure the Reflector.
#pragma once

#include "AOF.h"

class AOF_Gaussian : public AOF {
 public:
  AOF_Gaussian(IvPDomain domain) : AOF(domain) {}

  using AOF::setParam;  // keep the string overload visible
  double evalPoint(std::vector<double> point) override;
  // "xcent", "ycent", "sigma", "range"; anything else returns false.
  bool setParam(std::string param, double value) override;

 private:
  double m_xcent = 0;
  double m_ycent = 0;
  double m_sigma = 1;
  double m_range = 100;
};
