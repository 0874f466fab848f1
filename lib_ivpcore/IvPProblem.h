// The IvP solver: the helm's multi-objective optimisation.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "IvPDomain.h"
#include "IvPFunction.h"

// Finds x* = argmax over the domain of sum_i pwt_i * f_i(x), exactly, by branch and bound
// over the functions' pieces (one search-tree layer per function). Functions may be defined
// over any subset of the domain's variables. The domain is first cut into blocks, each
// bounded by the sum of the functions' maxima over it, and searched best block first; inside
// a block, bounds over smaller boxes come from the functions' PieceIndex cells, and boxes of
// a few points are evaluated point by point. The previous decision seeds the incumbent.
//
// Ties: when the seed is optimal it is returned, so a steady problem gives a steady
// decision; otherwise the first maximiser in a fixed search order is returned. The same
// inputs always give the same output.
class IvPProblem {
 public:
  explicit IvPProblem(const IvPDomain& domain) : m_domain(domain) {}

  // Adds a function to the sum. The caller keeps ownership and keeps the function alive and
  // unchanged until the last solve(); its priority weight is read at solve time. Builds the
  // function's PieceIndex if its creator has not. Returns false (the function is not added,
  // getError() says why) if the function has no pieces, a piece outside its domain, or a
  // variable that is missing from the problem's domain or has different extents there.
  bool addOF(IvPFunction* ipf);
  void clearOFs() { m_ofs.clear(); }
  int getOFCount() const { return static_cast<int>(m_ofs.size()); }

  // The previous decision in native values, one per domain variable, in domain order.
  void setSeed(const std::vector<double>& native) { m_seed = native; }
  void clearSeed() { m_seed.clear(); }

  // Returns true with a decision for every variable; false if there are no functions or a
  // non-optional variable is in no function (getMissingVars(); the decision for the other
  // variables is still made).
  bool solve();

  double getResultVal() const { return m_value; }
  bool hasDecision(const std::string& var) const;
  // Native value of the decision; the variable's low bound when there is none.
  double getResult(const std::string& var) const;
  // Point index per domain variable (0 for undecided variables).
  const std::vector<int>& getResultIndices() const { return m_result; }
  const std::vector<std::string>& getMissingVars() const { return m_missing; }
  const std::string& getError() const { return m_error; }
  // Search-tree nodes expanded by the last solve, for benchmarks and tests.
  unsigned long long getNodeCount() const { return m_nodes; }

 private:
  struct Layer {
    const PieceIndex* index = nullptr;
    std::vector<int> var;  // function variable -> domain variable
    double w = 0;
    double gmax = 0;  // weighted maximum over the whole function
    double gmin = 0;
    int pieces = 0;
  };

  double weightedPieceMax(const Layer& ly, int piece) const;
  double cellBound(const Layer& ly, const int* box) const;
  double maxOver(const int* box, const double* coef) const;
  void searchBlocks();
  void dive(int layer);
  void visit(int layer, uint32_t piece, double max_parent);
  void enumerate(int layer);
  bool seedIncumbent();

  IvPDomain m_domain;
  std::vector<IvPFunction*> m_ofs;
  std::vector<double> m_seed;

  // Search state, sized per solve.
  std::vector<Layer> m_layers;
  // Per search level (the box after choosing pieces of layers 0..L-1): an upper bound of
  // each layer's function over that box, and suffix sums of those bounds. Children start
  // from their parent's bounds and tighten them only when those fail to prune.
  std::vector<double> m_ub;      // (K+1) rows of K
  std::vector<double> m_ubrest;  // (K+1) rows of K+1: m_ubrest[L][j] = sum of m_ub[L][j..K-1]
  std::vector<int> m_box;        // per layer: lo/hi per domain variable
  std::vector<double> m_coef;    // per layer: accumulated coefficients then constant
  std::vector<int> m_query;      // per layer: the box projected onto that layer's variables
  std::vector<std::pair<double, uint32_t>> m_root_order;
  std::vector<int> m_best_point;
  double m_best = 0;
  double m_tol = 0;
  bool m_have_best = false;
  unsigned long long m_nodes = 0;

  std::vector<int> m_result;
  std::vector<bool> m_decided;
  double m_value = 0;
  std::vector<std::string> m_missing;
  std::string m_error;
};
