#include "AOF_Linear.h"

bool AOF_Linear::setParam(std::string param, double value) {
  if (param == "mcoeff")
    m_coeff = value;
  else if (param == "ncoeff")
    n_coeff = value;
  else if (param == "bscalar")
    b_scalar = value;
  else
    return false;
  return true;
}

double AOF_Linear::evalPoint(std::vector<double> point) {
  return m_coeff * extract("x", point) + n_coeff * extract("y", point) + b_scalar;
}
