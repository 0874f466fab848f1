#include "OneVarFunction.h"

#include <algorithm>
#include <cmath>

IvPFunction* buildOneVarFunction(const IvPDomain& domain, const std::vector<double>& values) {
  if (domain.size() != 1 || values.size() != domain.getVarPoints(0) || values.empty())
    return nullptr;
  double lo = *std::min_element(values.begin(), values.end());
  double hi = *std::max_element(values.begin(), values.end());
  // Points within this of the line count as on it: rounding noise, not a real bend.
  const double tol = 1e-9 * std::max({1.0, std::fabs(lo), std::fabs(hi)});
  auto* map = new PDMap(domain);
  const int n = static_cast<int>(values.size());
  int start = 0;
  while (start < n) {
    double slope = start + 1 < n ? values[start + 1] - values[start] : 0.0;
    int end = std::min(start + 1, n - 1);
    while (end + 1 < n &&
           std::fabs(values[start] + slope * (end + 1 - start) - values[end + 1]) <= tol)
      ++end;
    IvPBox box(1);
    box.setPTS(0, start, end);
    box.setWT(0, slope);
    box.setWT(1, values[start] - slope * start);
    map->addBox(box);
    start = end + 1;
  }
  map->updateGrid();
  return new IvPFunction(map);
}
