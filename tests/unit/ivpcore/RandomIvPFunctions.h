// Random domains and piecewise-linear functions for solver oracle tests and benchmarks.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "IvPFunction.h"

namespace ivptest {

// A domain of `dims` variables named x0, x1, ... with about `total_points` points in all.
inline IvPDomain randomDomain(std::mt19937& rng, int dims, int total_points) {
  IvPDomain dom;
  double per = std::pow(std::max(total_points, 1), 1.0 / dims);
  for (int d = 0; d < dims; ++d) {
    std::uniform_real_distribution<double> f(0.5, 1.5);
    unsigned int pts = std::max(1u, static_cast<unsigned int>(per * f(rng)));
    double low = std::uniform_int_distribution<int>(-50, 50)(rng);
    double delta = std::uniform_int_distribution<int>(1, 4)(rng) * 0.5;
    dom.addDomain("x" + std::to_string(d), low, low + delta * (pts - 1), pts);
  }
  return dom;
}

// Splits the domain into about `pieces` boxes: a uniform tiling, or random guillotine cuts
// (non-uniform sizes), each with a random linear function. With `integer_values` the
// functions are constants from a small set, which makes ties common.
inline PDMap* randomPDMap(std::mt19937& rng, const IvPDomain& dom, int pieces, bool uniform,
                          bool integer_values) {
  const int dim = static_cast<int>(dom.size());
  std::vector<IvPBox> boxes;
  IvPBox whole(dim);
  for (int d = 0; d < dim; ++d) whole.setPTS(d, 0, static_cast<int>(dom.getVarPoints(d)) - 1);
  pieces = std::max(1, std::min<int>(pieces, static_cast<int>(dom.getTotalPts())));
  if (uniform) {
    double per = std::pow(pieces, 1.0 / dim);
    std::vector<int> edge(dim);
    for (int d = 0; d < dim; ++d)
      edge[d] = std::max(1, static_cast<int>(std::ceil(dom.getVarPoints(d) / std::max(per, 1.0))));
    std::vector<int> lo(dim, 0);
    while (true) {
      IvPBox b(dim);
      for (int d = 0; d < dim; ++d)
        b.setPTS(d, lo[d], std::min<int>(lo[d] + edge[d] - 1, dom.getVarPoints(d) - 1));
      boxes.push_back(b);
      int d = 0;
      while (d < dim && lo[d] + edge[d] >= static_cast<int>(dom.getVarPoints(d))) {
        lo[d] = 0;
        ++d;
      }
      if (d == dim) break;
      lo[d] += edge[d];
    }
  } else {
    boxes.push_back(whole);
    int stuck = 0;
    while (static_cast<int>(boxes.size()) < pieces && stuck < 100) {
      size_t i = std::uniform_int_distribution<size_t>(0, boxes.size() - 1)(rng);
      int d = std::uniform_int_distribution<int>(0, dim - 1)(rng);
      IvPBox& b = boxes[i];
      if (b.extent(d) < 2) {
        ++stuck;
        continue;
      }
      stuck = 0;
      int cut = std::uniform_int_distribution<int>(b.pt(d, 0), b.pt(d, 1) - 1)(rng);
      IvPBox upper = b;
      upper.setPTS(d, cut + 1, b.pt(d, 1));
      b.setPTS(d, b.pt(d, 0), cut);
      boxes.push_back(upper);
    }
  }
  std::uniform_real_distribution<double> slope(-3, 3), offset(-100, 100);
  std::uniform_int_distribution<int> level(0, 4);
  auto* map = new PDMap(dom);
  for (IvPBox& b : boxes) {
    for (int d = 0; d < dim; ++d)
      b.setWT(d, integer_values ? 0.0 : slope(rng) * 10.0 / dom.getVarPoints(d));
    b.setWT(dim, integer_values ? 25.0 * level(rng) : offset(rng));
    map->addBox(b);
  }
  map->updateGrid();
  return map;
}

// A function over a random non-empty subset of the domain's variables.
inline IvPFunction* randomFunction(std::mt19937& rng, const IvPDomain& dom, int pieces,
                                   bool uniform, bool integer_values) {
  IvPDomain sub;
  while (sub.size() == 0)
    for (unsigned int d = 0; d < dom.size(); ++d)
      if (std::uniform_int_distribution<int>(0, 2)(rng) > 0)
        sub.addDomain(dom.getVarName(d), dom.getVarLow(d), dom.getVarHigh(d), dom.getVarPoints(d));
  return new IvPFunction(randomPDMap(rng, sub, pieces, uniform, integer_values));
}

}  // namespace ivptest
