#include "AOF_Gaussian.h"

#include <cmath>

bool AOF_Gaussian::setParam(std::string param, double value) {
  if (param == "xcent")
    m_xcent = value;
  else if (param == "ycent")
    m_ycent = value;
  else if (param == "sigma")
    m_sigma = value;
  else if (param == "range")
    m_range = value;
  else
    return false;
  return true;
}

double AOF_Gaussian::evalPoint(std::vector<double> point) {
  const double dx = extract("x", point) - m_xcent;
  const double dy = extract("y", point) - m_ycent;
  return m_range * std::exp(-(dx * dx + dy * dy) / (2 * m_sigma * m_sigma));
}
