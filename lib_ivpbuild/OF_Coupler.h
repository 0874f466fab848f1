// Combines two functions over disjoint variables into one over their union (guide 9.2.3).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "IvPFunction.h"

// couple(a, b, wa, wb) gives g(x, y) = wa*a(x) + wb*b(y), one piece per pair of pieces,
// then by default rescaled so that its range is exactly [0, 100] (a constant result becomes
// the top of the range). The Coupler takes ownership of the two inputs and deletes them
// when it is destroyed; the caller owns the result.
class OF_Coupler {
 public:
  // Null (with a warning) if an input is null or empty, the two share a variable, or the
  // result would exceed 5,000,000 pieces.
  IvPFunction* couple(IvPFunction* ipf_a, IvPFunction* ipf_b, double wt_a = 50, double wt_b = 50);

  // Normalisation of the result: off, or onto another range (min < max).
  void disableNormalize() { m_normalize = false; }
  bool setNormalRange(double min, double max);

  std::string getWarnings() const { return m_warnings; }

 private:
  std::vector<std::unique_ptr<IvPFunction>> m_owned;
  bool m_normalize = true;
  double m_norm_min = 0;
  double m_norm_max = 100;
  std::string m_warnings;
};
