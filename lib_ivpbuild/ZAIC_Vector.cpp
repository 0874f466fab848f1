#include "ZAIC_Vector.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "OneVarFunction.h"

IvPFunction* ZAIC_Vector::extractIvPFunction() {
  if (!stateOK()) return nullptr;
  if (m_dvals.empty() || m_dvals.size() != m_rvals.size()) {
    fatal("domain and range vectors must be non-empty and of equal length");
    return nullptr;
  }
  std::vector<std::pair<double, double>> pairs;
  for (size_t i = 0; i < m_dvals.size(); ++i) {
    if (!std::isfinite(m_dvals[i]) || !std::isfinite(m_rvals[i])) {
      fatal("non-finite value in the domain or range vector");
      return nullptr;
    }
    pairs.emplace_back(m_dvals[i], m_rvals[i]);
  }
  std::sort(pairs.begin(), pairs.end());
  for (size_t i = 1; i < pairs.size(); ++i)
    if (pairs[i].first == pairs[i - 1].first) {
      fatal("domain value " + std::to_string(pairs[i].first) + " given twice");
      return nullptr;
    }

  std::vector<double> values(points());
  size_t seg = 0;
  for (int i = 0; i < points(); ++i) {
    const double x = pointValue(i);
    if (x <= pairs.front().first) {
      values[i] = pairs.front().second;
      continue;
    }
    if (x >= pairs.back().first) {
      values[i] = pairs.back().second;
      continue;
    }
    while (pairs[seg + 1].first < x) ++seg;
    const auto& [x0, y0] = pairs[seg];
    const auto& [x1, y1] = pairs[seg + 1];
    values[i] = y0 + (y1 - y0) * (x - x0) / (x1 - x0);
  }
  return buildOneVarFunction(m_domain, values);
}
