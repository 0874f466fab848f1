#include "IvPProblem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

bool IvPProblem::addOF(IvPFunction* ipf) {
  if (!ipf) {
    m_error = "null objective function";
    return false;
  }
  PDMap* map = ipf->getPDMap();
  const IvPDomain& fdom = map->getDomain();
  const std::string name = ipf->getContextStr().empty() ? "function" : ipf->getContextStr();
  if (map->size() == 0 || fdom.size() == 0) {
    m_error = name + ": no pieces";
    return false;
  }
  for (unsigned int v = 0; v < fdom.size(); ++v) {
    int d = m_domain.getIndex(fdom.getVarName(v));
    if (d < 0 || !fdom.sameVar(v, m_domain, d)) {
      m_error = name + ": variable " + fdom.getVarName(v) +
                (d < 0 ? " is not in the domain" : " has extents that differ from the domain's");
      return false;
    }
  }
  std::string why;
  if (!map->checkBounds(why)) {
    m_error = name + ": " + why;
    return false;
  }
  if (!map->getIndex()) map->updateGrid();
  m_ofs.push_back(ipf);
  return true;
}

bool IvPProblem::hasDecision(const std::string& var) const {
  int d = m_domain.getIndex(var);
  return d >= 0 && d < static_cast<int>(m_decided.size()) && m_decided[d];
}

double IvPProblem::getResult(const std::string& var) const {
  int d = m_domain.getIndex(var);
  if (d < 0) return 0;
  if (d >= static_cast<int>(m_result.size())) return m_domain.getVarLow(d);
  return m_domain.getVal(d, m_result[d]);
}

double IvPProblem::weightedPieceMax(const Layer& ly, int piece) const {
  return ly.w > 0 ? ly.w * ly.index->pieceMax(piece) : ly.w * ly.index->pieceMin(piece);
}

// Upper bound of a weighted function over a box of the domain, from its grid cells. Large
// boxes overlap many cells; there the global maximum is as good and cheaper.
double IvPProblem::cellBound(const Layer& ly, const int* box) const {
  const int fdim = static_cast<int>(ly.var.size());
  int lo[16], hi[16];
  if (fdim > 16) return ly.gmax;
  for (int v = 0; v < fdim; ++v) {
    lo[v] = box[2 * ly.var[v]];
    hi[v] = box[2 * ly.var[v] + 1];
  }
  const PieceGrid& grid = ly.index->grid();
  if (grid.cellsOverlapping(lo, hi) > 24) return ly.gmax;
  double bound = -std::numeric_limits<double>::infinity();
  if (ly.w > 0)
    grid.forEachCell(lo, hi, [&](size_t c) { bound = std::max(bound, ly.w * ly.index->cellMax(c)); });
  else
    grid.forEachCell(lo, hi, [&](size_t c) { bound = std::max(bound, ly.w * ly.index->cellMin(c)); });
  return std::min(bound, ly.gmax);
}

double IvPProblem::maxOver(const int* box, const double* coef) const {
  const int dim = static_cast<int>(m_domain.size());
  double v = coef[dim];
  for (int d = 0; d < dim; ++d) v += coef[d] * (coef[d] > 0 ? box[2 * d + 1] : box[2 * d]);
  return v;
}

bool IvPProblem::seedIncumbent() {
  const int dim = static_cast<int>(m_domain.size());
  if (static_cast<int>(m_seed.size()) != dim) return false;
  std::vector<int> point(dim);
  for (int d = 0; d < dim; ++d) point[d] = static_cast<int>(m_domain.getDiscreteVal(d, m_seed[d]));
  double total = 0;
  int fp[16];
  for (const Layer& ly : m_layers) {
    const int fdim = static_cast<int>(ly.var.size());
    if (fdim > 16) return false;
    for (int v = 0; v < fdim; ++v) fp[v] = point[ly.var[v]];
    int piece = ly.index->grid().findPoint(fp);
    if (piece < 0) return false;
    const double* w = ly.index->wts(piece);
    double f = w[fdim];
    for (int v = 0; v < fdim; ++v) f += w[v] * fp[v];
    total += ly.w * f;
  }
  m_best = total;
  m_best_point = point;
  m_have_best = true;
  return true;
}

void IvPProblem::visit(int layer, uint32_t piece, double max_parent) {
  const Layer& ly = m_layers[layer];
  const int dim = static_cast<int>(m_domain.size());
  const int K = static_cast<int>(m_layers.size());
  // Cheap test first: the parent's best plus this piece's best cannot beat the incumbent.
  if (max_parent + weightedPieceMax(ly, piece) + m_rest[layer + 1] <= m_best + m_tol) return;

  const int* pbox = &m_box[static_cast<size_t>(layer) * 2 * dim];
  const double* pcoef = &m_coef[static_cast<size_t>(layer) * (dim + 1)];
  int* box = &m_box[static_cast<size_t>(layer + 1) * 2 * dim];
  double* coef = &m_coef[static_cast<size_t>(layer + 1) * (dim + 1)];
  std::copy(pbox, pbox + 2 * dim, box);
  std::copy(pcoef, pcoef + dim + 1, coef);
  const int* lh = ly.index->lohi(static_cast<int>(piece));
  const double* w = ly.index->wts(static_cast<int>(piece));
  const int fdim = static_cast<int>(ly.var.size());
  for (int v = 0; v < fdim; ++v) {
    const int d = ly.var[v];
    box[2 * d] = std::max(box[2 * d], lh[2 * v]);
    box[2 * d + 1] = std::min(box[2 * d + 1], lh[2 * v + 1]);
    coef[d] += ly.w * w[v];
  }
  coef[dim] += ly.w * w[fdim];
  ++m_nodes;

  const double here = maxOver(box, coef);
  if (layer + 1 == K) {
    if (!m_have_best || here > m_best + m_tol) {
      m_best = here;
      m_have_best = true;
      for (int d = 0; d < dim; ++d) m_best_point[d] = coef[d] > 0 ? box[2 * d + 1] : box[2 * d];
    }
    return;
  }
  // Tighten the bound of the layers below one function at a time, stopping as soon as it
  // falls under the incumbent.
  double bound = here + m_rest[layer + 1];
  if (bound <= m_best + m_tol) return;
  for (int j = layer + 1; j < K; ++j) {
    bound -= m_layers[j].gmax - cellBound(m_layers[j], box);
    if (bound <= m_best + m_tol) return;
  }
  dive(layer + 1);
}

void IvPProblem::dive(int layer) {
  const Layer& ly = m_layers[layer];
  const int dim = static_cast<int>(m_domain.size());
  const int* box = &m_box[static_cast<size_t>(layer) * 2 * dim];
  const double max_parent = maxOver(box, &m_coef[static_cast<size_t>(layer) * (dim + 1)]);

  if (layer == 0) {
    // At the root every piece is a candidate: visit the promising ones best-first, which
    // finds a strong incumbent early and lets the loop stop at the first hopeless piece.
    std::vector<std::pair<double, uint32_t>> order;
    for (int p = 0; p < ly.pieces; ++p) {
      double m = weightedPieceMax(ly, p);
      if (m + m_rest[1] > m_best + m_tol || !m_have_best) order.emplace_back(m, p);
    }
    std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
      return a.first > b.first || (a.first == b.first && a.second < b.second);
    });
    for (const auto& [m, p] : order) {
      if (m_have_best && m + m_rest[1] <= m_best + m_tol) break;
      visit(0, p, max_parent);
    }
    return;
  }

  const int fdim = static_cast<int>(ly.var.size());
  int* q = &m_query[static_cast<size_t>(layer) * 2 * dim];
  for (int v = 0; v < fdim; ++v) {
    q[v] = box[2 * ly.var[v]];
    q[dim + v] = box[2 * ly.var[v] + 1];
  }
  ly.index->grid().forEachIntersecting(q, q + dim,
                                       [&](uint32_t p) { visit(layer, p, max_parent); });
}

bool IvPProblem::solve() {
  const int dim = static_cast<int>(m_domain.size());
  m_error.clear();
  m_missing.clear();
  m_nodes = 0;
  m_value = 0;
  m_result.assign(dim, 0);
  m_decided.assign(dim, false);
  if (dim == 0) {
    m_error = "empty domain";
    return false;
  }
  if (m_ofs.empty()) {
    m_error = "no objective functions";
    return false;
  }

  // Layers: one per function with a non-zero weight, the widest-ranging first, since those
  // separate good regions from bad ones soonest.
  m_layers.clear();
  double scale = 0;
  for (IvPFunction* f : m_ofs) {
    const IvPDomain& fdom = f->getDomain();
    for (unsigned int v = 0; v < fdom.size(); ++v) m_decided[m_domain.getIndex(fdom.getVarName(v))] = true;
    if (f->getPWT() == 0) continue;
    Layer ly;
    ly.index = f->getPDMap()->getIndex();
    ly.w = f->getPWT();
    ly.pieces = f->size();
    for (unsigned int v = 0; v < fdom.size(); ++v) ly.var.push_back(m_domain.getIndex(fdom.getVarName(v)));
    ly.gmax = ly.w > 0 ? ly.w * ly.index->maxVal() : ly.w * ly.index->minVal();
    ly.gmin = ly.w > 0 ? ly.w * ly.index->minVal() : ly.w * ly.index->maxVal();
    scale += std::max(std::fabs(ly.gmax), std::fabs(ly.gmin));
    m_layers.push_back(std::move(ly));
  }
  std::stable_sort(m_layers.begin(), m_layers.end(), [](const Layer& a, const Layer& b) {
    return a.gmax - a.gmin > b.gmax - b.gmin;
  });
  const int K = static_cast<int>(m_layers.size());
  m_rest.assign(K + 1, 0);
  for (int j = K - 1; j >= 0; --j) m_rest[j] = m_rest[j + 1] + m_layers[j].gmax;
  // Improvements smaller than this are rounding noise; ignoring them keeps the seed when
  // it ties, and keeps the answer within ~1e-11 relative of the true optimum.
  m_tol = 1e-12 * scale;

  m_box.assign(static_cast<size_t>(K + 1) * 2 * dim, 0);
  m_coef.assign(static_cast<size_t>(K + 1) * (dim + 1), 0.0);
  m_query.assign(static_cast<size_t>(K + 1) * 2 * dim, 0);
  for (int d = 0; d < dim; ++d) m_box[2 * d + 1] = static_cast<int>(m_domain.getVarPoints(d)) - 1;
  m_best_point.assign(dim, 0);
  m_have_best = false;
  m_best = -std::numeric_limits<double>::infinity();
  seedIncumbent();
  if (K > 0) dive(0);
  if (!m_have_best && K == 0) m_have_best = true;  // all weights zero: any point is optimal

  m_result = m_best_point;
  for (int d = 0; d < dim; ++d)
    if (!m_decided[d]) m_result[d] = 0;
  // Report the value as the plain weighted sum at the decision, the same arithmetic a
  // brute-force evaluation does.
  double total = 0;
  for (IvPFunction* f : m_ofs) {
    if (f->getPWT() == 0) continue;
    const IvPDomain& fdom = f->getDomain();
    std::vector<int> fp(fdom.size());
    for (unsigned int v = 0; v < fdom.size(); ++v) fp[v] = m_result[m_domain.getIndex(fdom.getVarName(v))];
    double fv = 0;
    if (!f->evalIndexPoint(fp, fv)) {
      m_error = "no point lies in a piece of every function";
      return false;
    }
    total += f->getPWT() * fv;
  }
  m_value = total;

  for (int d = 0; d < dim; ++d)
    if (!m_decided[d] && !m_domain.getVarOptional(d)) m_missing.push_back(m_domain.getVarName(d));
  if (!m_missing.empty()) {
    m_error = "missing decision variables:";
    for (const std::string& v : m_missing) m_error += " " + v;
    return false;
  }
  return true;
}
