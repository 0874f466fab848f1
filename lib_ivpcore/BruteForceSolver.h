// Reference solver: evaluates the weighted sum at every point of the domain.
#pragma once

#include <string>
#include <vector>

#include "IvPDomain.h"
#include "IvPFunction.h"

struct BruteForceResult {
  double value = 0;
  std::vector<int> point;  // first maximiser in row-major order (last variable slowest)
  double points_evaluated = 0;
};

// The oracle the branch-and-bound solver is tested and benchmarked against. Zero-weight
// functions are skipped; points outside some function's pieces are not candidates.
// Returns false with `error` set if no point is covered by every function or a function
// does not fit the domain.
bool bruteForceSolve(const IvPDomain& domain, const std::vector<const IvPFunction*>& ofs,
                     BruteForceResult& result, std::string& error);
