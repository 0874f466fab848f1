#include "SnapValue.h"

#include <cmath>

double snapValue(double value, double snap) {
  if (!(snap > 0) || !std::isfinite(value)) return value;
  const double r = std::round(value / snap) * snap;
  return (r == 0) ? 0 : r;  // no "-0" in serialized vertices
}
