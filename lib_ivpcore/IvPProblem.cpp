#include "IvPProblem.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace {

// Boxes with at most this many points are searched point by point.
constexpr double kEnumeratePoints = 16;
// A function's bound over a box is read from at most this many grid cells; beyond that the
// bound inherited from the parent box is kept.
constexpr double kMaxBoundCells = 8;
// Cells holding at most this many pieces are bounded exactly over the box.
constexpr long kExactCellPieces = 4;

}  // namespace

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
  // An index built from the pieces has already checked them against the domain.
  std::string why;
  if (!map->getIndex() && !map->checkBounds(why)) {
    m_error = name + ": " + why;
    return false;
  }
  if (!map->getIndex()) map->updateGrid();
  if (!map->getIndex()->boundsOK()) {
    map->checkBounds(why);
    m_error = name + ": " + why;
    return false;
  }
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

// Upper bound of a weighted function over a box of the domain, read from the grid cells the
// box overlaps: a cell with few pieces gives the exact maximum of those pieces over their
// intersection with the box, a crowded cell its precomputed maximum. A box overlapping many
// cells gets the global maximum (the caller keeps the tighter inherited bound).
double IvPProblem::cellBound(const Layer& ly, const int* box) const {
  const int fdim = static_cast<int>(ly.var.size());
  int lo[16], hi[16];
  if (fdim > 16) return ly.gmax;
  for (int v = 0; v < fdim; ++v) {
    lo[v] = box[2 * ly.var[v]];
    hi[v] = box[2 * ly.var[v] + 1];
  }
  const PieceGrid& grid = ly.index->grid();
  if (grid.cellsOverlapping(lo, hi) > kMaxBoundCells) return ly.gmax;
  double bound = -std::numeric_limits<double>::infinity();
  const double w = ly.w;
  grid.forEachCell(lo, hi, [&](size_t c) {
    const uint32_t* first = grid.cellBegin(c);
    const uint32_t* last = grid.cellEnd(c);
    if (last - first > kExactCellPieces) {
      bound = std::max(bound, w > 0 ? w * ly.index->cellMax(c) : w * ly.index->cellMin(c));
      return;
    }
    for (const uint32_t* it = first; it != last; ++it) {
      const int* lh = ly.index->lohi(static_cast<int>(*it));
      const double* wt = ly.index->wts(static_cast<int>(*it));
      double v = w * wt[fdim];
      bool meets = true;
      for (int d = 0; d < fdim && meets; ++d) {
        const int a = std::max(lh[2 * d], lo[d]);
        const int b = std::min(lh[2 * d + 1], hi[d]);
        meets = a <= b;
        const double slope = w * wt[d];
        v += slope * (slope > 0 ? b : a);
      }
      if (meets) bound = std::max(bound, v);
    }
  });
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
  // Cheap test first: the parent's best plus this piece's best cannot beat the incumbent.
  const int K = static_cast<int>(m_layers.size());
  const double* ub_parent = &m_ub[static_cast<size_t>(layer) * K];
  const double* rest_parent = &m_ubrest[static_cast<size_t>(layer) * (K + 1)];
  if (max_parent + weightedPieceMax(ly, piece) + rest_parent[layer + 1] <= m_best + m_tol) return;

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
  // The parent's bounds hold for this smaller box too; tighten them one function at a time
  // only while they fail to prune.
  double bound = here + rest_parent[layer + 1];
  if (bound <= m_best + m_tol) return;
  double* ub = &m_ub[static_cast<size_t>(layer + 1) * K];
  for (int j = layer + 1; j < K; ++j) {
    ub[j] = std::min(ub_parent[j], cellBound(m_layers[j], box));
    bound -= ub_parent[j] - ub[j];
    if (bound <= m_best + m_tol) return;
  }
  double* rest = &m_ubrest[static_cast<size_t>(layer + 1) * (K + 1)];
  rest[K] = 0;
  for (int j = K - 1; j > layer; --j) rest[j] = rest[j + 1] + ub[j];
  // In a box of a few points, evaluating the remaining functions point by point is cheaper
  // than intersecting their pieces layer by layer.
  double volume = 1;
  for (int d = 0; d < dim; ++d) volume *= box[2 * d + 1] - box[2 * d] + 1;
  if (volume <= kEnumeratePoints && dim <= 16)
    enumerate(layer + 1);
  else
    dive(layer + 1);
}

void IvPProblem::enumerate(int layer) {
  const int dim = static_cast<int>(m_domain.size());
  const int K = static_cast<int>(m_layers.size());
  const int* box = &m_box[static_cast<size_t>(layer) * 2 * dim];
  const double* coef = &m_coef[static_cast<size_t>(layer) * (dim + 1)];
  const double* rest = &m_ubrest[static_cast<size_t>(layer) * (K + 1)];
  int p[16], fp[16];
  for (int d = 0; d < dim; ++d) p[d] = box[2 * d];
  while (true) {
    ++m_nodes;
    double val = coef[dim];
    for (int d = 0; d < dim; ++d) val += coef[d] * p[d];
    bool alive = true;
    for (int j = layer; j < K && alive; ++j) {
      // Stop on this point once even the best the other functions can give is not enough.
      if (val + rest[j] <= m_best + m_tol) {
        alive = false;
        break;
      }
      const Layer& ly = m_layers[j];
      const int fdim = static_cast<int>(ly.var.size());
      for (int v = 0; v < fdim; ++v) fp[v] = p[ly.var[v]];
      const int piece = ly.index->grid().findPoint(fp);
      if (piece < 0) {
        alive = false;
        break;
      }
      const double* w = ly.index->wts(piece);
      double f = w[fdim];
      for (int v = 0; v < fdim; ++v) f += w[v] * fp[v];
      val += ly.w * f;
    }
    if (alive && (!m_have_best || val > m_best + m_tol)) {
      m_best = val;
      m_have_best = true;
      std::copy(p, p + dim, m_best_point.begin());
    }
    int d = 0;
    while (d < dim && p[d] == box[2 * d + 1]) {
      p[d] = box[2 * d];
      ++d;
    }
    if (d == dim) return;
    ++p[d];
  }
}

void IvPProblem::searchBlocks() {
  const int dim = static_cast<int>(m_domain.size());
  const int K = static_cast<int>(m_layers.size());
  // Blocks: powers-of-two edges, doubled on the dimension with the most blocks until there
  // are few enough that bounding them all stays a small part of a solve.
  size_t total_pieces = 0;
  for (const Layer& ly : m_layers) total_pieces += ly.pieces;
  const double target = std::clamp(static_cast<double>(total_pieces) / 16, 16.0, 512.0);
  std::vector<int> edge(dim, 1), shift(dim, 0), count(dim), points(dim);
  for (int d = 0; d < dim; ++d) points[d] = static_cast<int>(m_domain.getVarPoints(d));
  // Start no finer than the grids of the functions with many pieces, so that their cells
  // nest inside blocks and give the block bounds directly.
  for (const Layer& ly : m_layers)
    if (ly.pieces >= 64)
      for (size_t v = 0; v < ly.var.size(); ++v)
        shift[ly.var[v]] =
            std::max(shift[ly.var[v]], ly.index->grid().cellShift(static_cast<int>(v)));
  for (int d = 0; d < dim; ++d) edge[d] = 1 << shift[d];
  while (true) {
    double blocks = 1;
    int most = 0;
    for (int d = 0; d < dim; ++d) {
      count[d] = static_cast<int>((static_cast<long long>(points[d]) + edge[d] - 1) / edge[d]);
      blocks *= count[d];
      if (count[d] > count[most]) most = d;
    }
    if (blocks <= target || count[most] == 1 || shift[most] >= 30) break;
    edge[most] *= 2;
    shift[most] += 1;
  }

  // Each layer's maximum over each block of its own variables, from one pass over its
  // pieces.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> proj(K);
  std::vector<std::vector<size_t>> pstride(K);
  for (int j = 0; j < K; ++j) {
    const Layer& ly = m_layers[j];
    const int fdim = static_cast<int>(ly.var.size());
    size_t n = 1;
    pstride[j].resize(fdim);
    for (int v = 0; v < fdim; ++v) {
      pstride[j][v] = n;
      n *= count[ly.var[v]];
    }
    proj[j].assign(n, -inf);
    const PieceGrid& grid = ly.index->grid();
    bool cells_fit = fdim <= 16;
    for (int v = 0; v < fdim && cells_fit; ++v) cells_fit = grid.cellShift(v) <= shift[ly.var[v]];
    if (cells_fit) {
      // The function's grid cells nest inside the blocks: its precomputed cell maxima give
      // the block maxima exactly, without touching the pieces.
      int cc[16] = {0}, drop[16];
      for (int v = 0; v < fdim; ++v) drop[v] = shift[ly.var[v]] - grid.cellShift(v);
      const size_t ncells = grid.cellCount();
      for (size_t cell = 0; cell < ncells; ++cell) {
        size_t at = 0;
        for (int v = 0; v < fdim; ++v) at += (cc[v] >> drop[v]) * pstride[j][v];
        const double m = ly.w > 0 ? ly.w * ly.index->cellMax(cell) : ly.w * ly.index->cellMin(cell);
        proj[j][at] = std::max(proj[j][at], m);
        for (int v = 0; v < fdim && ++cc[v] == grid.cellsOnDim(v); ++v) cc[v] = 0;
      }
      continue;
    }
    std::vector<int> blo(fdim), bhi(fdim), bc(fdim), fedge(fdim), fshift(fdim);
    for (int v = 0; v < fdim; ++v) {
      fedge[v] = edge[ly.var[v]];
      fshift[v] = shift[ly.var[v]];
    }
    for (int p = 0; p < ly.pieces; ++p) {
      const int* lh = ly.index->lohi(p);
      const double* wt = ly.index->wts(p);
      bool one_block = true;
      size_t first = 0;
      for (int v = 0; v < fdim; ++v) {
        blo[v] = lh[2 * v] >> fshift[v];
        bhi[v] = lh[2 * v + 1] >> fshift[v];
        bc[v] = blo[v];
        one_block = one_block && blo[v] == bhi[v];
        first += blo[v] * pstride[j][v];
      }
      if (one_block) {  // the common case: the piece's own maximum is the block's bound
        proj[j][first] = std::max(proj[j][first], weightedPieceMax(ly, p));
        continue;
      }
      while (true) {
        double val = ly.w * wt[fdim];
        size_t at = 0;
        for (int v = 0; v < fdim; ++v) {
          const int e = fedge[v];
          const int a = std::max(lh[2 * v], bc[v] * e);
          const int b =
              static_cast<int>(std::min<long long>(lh[2 * v + 1], 1LL * bc[v] * e + e - 1));
          const double slope = ly.w * wt[v];
          val += slope * (slope > 0 ? b : a);
          at += bc[v] * pstride[j][v];
        }
        proj[j][at] = std::max(proj[j][at], val);
        int v = 0;
        while (v < fdim && bc[v] == bhi[v]) {
          bc[v] = blo[v];
          ++v;
        }
        if (v == fdim) break;
        ++bc[v];
      }
    }
  }

  // Block bounds are the sums of the layers' block maxima; search the blocks best first.
  size_t nblocks = 1;
  for (int d = 0; d < dim; ++d) nblocks *= count[d];
  std::vector<double> block_ub(nblocks * K);
  std::vector<std::pair<double, uint32_t>> order;
  order.reserve(nblocks);
  std::vector<int> c(dim, 0);
  for (size_t b = 0; b < nblocks; ++b) {
    double total = 0;
    for (int j = 0; j < K; ++j) {
      size_t at = 0;
      for (size_t v = 0; v < m_layers[j].var.size(); ++v)
        at += c[m_layers[j].var[v]] * pstride[j][v];
      block_ub[b * K + j] = proj[j][at];
      total += proj[j][at];
    }
    if (total > -inf) order.emplace_back(total, static_cast<uint32_t>(b));
    for (int d = 0; d < dim && ++c[d] == count[d]; ++d) c[d] = 0;
  }
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
    return a.first > b.first || (a.first == b.first && a.second < b.second);
  });
  for (const auto& [total, b] : order) {
    if (m_have_best && total <= m_best + m_tol) break;
    size_t rem = b;
    for (int d = 0; d < dim; ++d) {
      const int cd = static_cast<int>(rem % count[d]);  // once per searched block only
      rem /= count[d];
      m_box[2 * d] = cd * edge[d];
      m_box[2 * d + 1] =
          static_cast<int>(std::min<long long>(1LL * cd * edge[d] + edge[d], points[d]) - 1);
    }
    m_ubrest[K] = 0;
    for (int j = K - 1; j >= 0; --j) {
      m_ub[j] = block_ub[b * K + j];
      m_ubrest[j] = m_ubrest[j + 1] + m_ub[j];
    }
    dive(0);
  }
}

void IvPProblem::dive(int layer) {
  const Layer& ly = m_layers[layer];
  const int dim = static_cast<int>(m_domain.size());
  const int* box = &m_box[static_cast<size_t>(layer) * 2 * dim];
  const double max_parent = maxOver(box, &m_coef[static_cast<size_t>(layer) * (dim + 1)]);

  if (layer == 0) {
    // At the root (one block of the domain) visit the promising pieces best-first, which
    // finds a strong incumbent early and lets the loop stop at the first hopeless piece.
    const int fdim = static_cast<int>(ly.var.size());
    int* q = &m_query[0];
    for (int v = 0; v < fdim; ++v) {
      q[v] = box[2 * ly.var[v]];
      q[dim + v] = box[2 * ly.var[v] + 1];
    }
    std::vector<std::pair<double, uint32_t>>& order = m_root_order;
    order.clear();
    ly.index->grid().forEachIntersecting(q, q + dim, [&](uint32_t p) {
      const double m = weightedPieceMax(ly, static_cast<int>(p));
      if (!m_have_best || m + m_ubrest[1] > m_best + m_tol) order.emplace_back(m, p);
    });
    std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
      return a.first > b.first || (a.first == b.first && a.second < b.second);
    });
    for (const auto& [m, p] : order) {
      if (m_have_best && m + m_ubrest[1] <= m_best + m_tol) break;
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
    for (unsigned int v = 0; v < fdom.size(); ++v)
      m_decided[m_domain.getIndex(fdom.getVarName(v))] = true;
    if (f->getPWT() == 0) continue;
    Layer ly;
    ly.index = f->getPDMap()->getIndex();
    ly.w = f->getPWT();
    ly.pieces = f->size();
    for (unsigned int v = 0; v < fdom.size(); ++v)
      ly.var.push_back(m_domain.getIndex(fdom.getVarName(v)));
    ly.gmax = ly.w > 0 ? ly.w * ly.index->maxVal() : ly.w * ly.index->minVal();
    ly.gmin = ly.w > 0 ? ly.w * ly.index->minVal() : ly.w * ly.index->maxVal();
    scale += std::max(std::fabs(ly.gmax), std::fabs(ly.gmin));
    m_layers.push_back(std::move(ly));
  }
  std::stable_sort(m_layers.begin(), m_layers.end(), [](const Layer& a, const Layer& b) {
    return a.gmax - a.gmin > b.gmax - b.gmin;
  });
  const int K = static_cast<int>(m_layers.size());
  m_ub.assign(static_cast<size_t>(K + 1) * K, 0.0);
  m_ubrest.assign(static_cast<size_t>(K + 1) * (K + 1), 0.0);
  for (int j = K - 1; j >= 0; --j) {
    m_ub[j] = m_layers[j].gmax;
    m_ubrest[j] = m_ubrest[j + 1] + m_layers[j].gmax;
  }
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
  if (K > 0) searchBlocks();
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
    for (unsigned int v = 0; v < fdom.size(); ++v)
      fp[v] = m_result[m_domain.getIndex(fdom.getVarName(v))];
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
