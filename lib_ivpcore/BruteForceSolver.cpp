#include "BruteForceSolver.h"

#include <limits>

bool bruteForceSolve(const IvPDomain& domain, const std::vector<const IvPFunction*>& ofs,
                     BruteForceResult& result, std::string& error) {
  const int dim = static_cast<int>(domain.size());
  if (dim == 0) {
    error = "empty domain";
    return false;
  }
  std::vector<std::vector<int>> var(ofs.size());
  for (size_t i = 0; i < ofs.size(); ++i) {
    const IvPDomain& fdom = ofs[i]->getDomain();
    for (unsigned int v = 0; v < fdom.size(); ++v) {
      int d = domain.getIndex(fdom.getVarName(v));
      if (d < 0) {
        error = "function variable " + fdom.getVarName(v) + " is not in the domain";
        return false;
      }
      var[i].push_back(d);
    }
  }
  std::vector<int> p(dim, 0);
  std::vector<int> fp;
  bool found = false;
  double best = -std::numeric_limits<double>::infinity();
  result.points_evaluated = 0;
  while (true) {
    double total = 0;
    bool covered = true;
    for (size_t i = 0; i < ofs.size() && covered; ++i) {
      if (ofs[i]->getPWT() == 0) continue;
      fp.resize(var[i].size());
      for (size_t v = 0; v < var[i].size(); ++v) fp[v] = p[var[i][v]];
      double fv = 0;
      covered = ofs[i]->evalIndexPoint(fp, fv);
      total += ofs[i]->getPWT() * fv;
    }
    result.points_evaluated += 1;
    if (covered && (!found || total > best)) {
      best = total;
      result.point = p;
      found = true;
    }
    int d = 0;
    while (d < dim && p[d] == static_cast<int>(domain.getVarPoints(d)) - 1) {
      p[d] = 0;
      ++d;
    }
    if (d == dim) break;
    ++p[d];
  }
  if (!found) {
    error = "no point lies in a piece of every function";
    return false;
  }
  result.value = best;
  return true;
}
