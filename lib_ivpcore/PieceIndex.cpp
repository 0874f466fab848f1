#include "PieceIndex.h"

#include <algorithm>
#include <limits>

PieceIndex::PieceIndex(const std::vector<int>& points, const std::vector<IvPBox>& boxes)
    : m_dim(static_cast<int>(points.size())) {
  const int dim = m_dim;
  m_lohi.reserve(boxes.size() * 2 * dim);
  m_wts.reserve(boxes.size() * (dim + 1));
  for (const IvPBox& b : boxes) {
    m_bounds_ok = m_bounds_ok && b.getDim() == dim;
    for (int d = 0; d < dim && b.getDim() == dim; ++d)
      m_bounds_ok =
          m_bounds_ok && b.pt(d, 0) >= 0 && b.pt(d, 0) <= b.pt(d, 1) && b.pt(d, 1) < points[d];
    for (int d = 0; d < dim; ++d) {
      // A box of the wrong dimension is given an empty range so it never matches.
      m_lohi.push_back(b.getDim() == dim ? b.pt(d, 0) : 0);
      m_lohi.push_back(b.getDim() == dim ? b.pt(d, 1) : -1);
    }
    for (int w = 0; w <= dim; ++w) m_wts.push_back(b.getDim() == dim ? b.wt(w) : 0.0);
    m_piece_max.push_back(b.getDim() == dim ? b.maxVal() : 0.0);
    m_piece_min.push_back(b.getDim() == dim ? b.minVal() : 0.0);
  }
  m_grid.build(points, m_lohi);
  if (!boxes.empty()) {
    m_max = *std::max_element(m_piece_max.begin(), m_piece_max.end());
    m_min = *std::min_element(m_piece_min.begin(), m_piece_min.end());
  }

  const double inf = std::numeric_limits<double>::infinity();
  const size_t ncells = m_grid.cellCount();
  m_cell_max.assign(ncells, -inf);
  m_cell_min.assign(ncells, inf);
  std::vector<int> clo(dim), chi(dim);
  for (size_t c = 0; c < ncells; ++c) {
    m_grid.cellBox(c, clo.data(), chi.data());
    for (const uint32_t* it = m_grid.cellBegin(c); it != m_grid.cellEnd(c); ++it) {
      const int* lh = lohi(static_cast<int>(*it));
      const double* w = wts(static_cast<int>(*it));
      // Extremes of the piece's plane over the part of the piece inside the cell.
      double hi = w[dim], lo = w[dim];
      for (int d = 0; d < dim; ++d) {
        int a = std::max(lh[2 * d], clo[d]);
        int b = std::min(lh[2 * d + 1], chi[d]);
        hi += w[d] * (w[d] > 0 ? b : a);
        lo += w[d] * (w[d] < 0 ? b : a);
      }
      m_cell_max[c] = std::max(m_cell_max[c], hi);
      m_cell_min[c] = std::min(m_cell_min[c], lo);
    }
  }
}
