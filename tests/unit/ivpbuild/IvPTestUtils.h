// Small helpers shared by the ivpbuild tests.
#pragma once

#include <cmath>
#include <vector>

#include "IvPFunction.h"

namespace ivptest {

// Value of a one-variable function at a native value; NaN when uncovered.
inline double at(const IvPFunction* f, double x) {
  double v = 0;
  if (!f || !f->evalPoint({x}, v)) return std::nan("");
  return v;
}

inline double at2(const IvPFunction* f, double x, double y) {
  double v = 0;
  if (!f || !f->evalPoint({x, y}, v)) return std::nan("");
  return v;
}

}  // namespace ivptest
