// f(x, y) = mcoeff * x + ncoeff * y + bscalar: the guide's example AOF (Listing 11.2), and a
// check that the Reflector represents a linear function exactly with one piece.
#pragma once

#include "AOF.h"

class AOF_Linear : public AOF {
 public:
  AOF_Linear(IvPDomain domain) : AOF(domain) {}

  using AOF::setParam;  // keep the string overload visible
  double evalPoint(std::vector<double> point) override;
  // "mcoeff", "ncoeff", "bscalar"; anything else returns false.
  bool setParam(std::string param, double value) override;

 private:
  double m_coeff = 0;
  double n_coeff = 0;
  double b_scalar = 0;
};
