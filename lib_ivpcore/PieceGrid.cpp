#include "PieceGrid.h"

#include <algorithm>
#include <cmath>

void PieceGrid::build(const std::vector<int>& points, const std::vector<int>& lohi) {
  m_dim = static_cast<int>(points.size());
  m_points = points;
  m_lohi = lohi;
  const size_t nbox = m_dim ? lohi.size() / (2 * m_dim) : 0;
  m_width.assign(m_dim, 1);
  m_shift.assign(m_dim, 0);
  m_ncells.assign(m_dim, 1);
  m_stride.assign(m_dim, 1);
  m_box_cells.assign(nbox * m_dim, 0);
  m_cell_start.clear();
  m_items.clear();
  if (m_dim == 0) return;

  // Cell width = the average box extent, so a typical box touches a few cells and a cell
  // holds a few boxes.
  for (int d = 0; d < m_dim; ++d) {
    double sum = 0;
    for (size_t b = 0; b < nbox; ++b)
      sum += lohi[2 * m_dim * b + 2 * d + 1] - lohi[2 * m_dim * b + 2 * d] + 1;
    double avg = nbox ? sum / nbox : points[d];
    avg = std::clamp(avg, 1.0, static_cast<double>(std::max(points[d], 1)));
    m_shift[d] = std::min(30, static_cast<int>(std::lround(std::log2(avg))));
    m_width[d] = 1 << m_shift[d];
  }
  // Keep the number of cells within a small multiple of the number of boxes, widening the
  // finest dimension until it fits.
  const double max_cells = 4.0 * std::max<size_t>(nbox, 1) + 16;
  while (true) {
    double total = 1;
    for (int d = 0; d < m_dim; ++d) {
      m_ncells[d] =
          static_cast<int>((std::max<long long>(points[d], 1) + m_width[d] - 1) / m_width[d]);
      total *= m_ncells[d];
    }
    if (total <= max_cells) break;
    int widest = 0;
    for (int d = 1; d < m_dim; ++d)
      if (m_ncells[d] > m_ncells[widest]) widest = d;
    if (m_ncells[widest] == 1 || m_shift[widest] >= 30) break;
    m_shift[widest] += 1;
    m_width[widest] = 1 << m_shift[widest];
  }
  size_t total = 1;
  for (int d = 0; d < m_dim; ++d) {
    m_stride[d] = total;
    total *= m_ncells[d];
  }

  std::vector<int> clo(m_dim), chi(m_dim);
  std::vector<uint32_t> counts(total + 1, 0);
  // A box with nothing inside the domain (bad input) is registered nowhere.
  auto box_cells = [&](size_t b) {
    bool inside = true;
    for (int d = 0; d < m_dim; ++d) {
      int l = std::max(0, lohi[2 * m_dim * b + 2 * d]);
      int h = std::min(points[d] - 1, lohi[2 * m_dim * b + 2 * d + 1]);
      inside = inside && l <= h;
      clo[d] = l >> m_shift[d];
      chi[d] = h >> m_shift[d];
      m_box_cells[b * m_dim + d] = clo[d];
    }
    return inside;
  };
  for (size_t b = 0; b < nbox; ++b) {
    if (!box_cells(b)) continue;
    forEachCellCoord(clo.data(), chi.data(), [&](size_t cell, const int*) { ++counts[cell + 1]; });
  }
  for (size_t c = 0; c < total; ++c) counts[c + 1] += counts[c];
  m_cell_start = counts;
  m_items.resize(counts[total]);
  for (size_t b = 0; b < nbox; ++b) {
    if (!box_cells(b)) continue;
    forEachCellCoord(clo.data(), chi.data(), [&](size_t cell, const int*) {
      m_items[counts[cell]++] = static_cast<uint32_t>(b);
    });
  }
}

void PieceGrid::cellBox(size_t cell, int* lo, int* hi) const {
  for (int d = m_dim - 1; d >= 0; --d) {
    int c = static_cast<int>(cell / m_stride[d]);
    cell -= c * m_stride[d];
    lo[d] = c * m_width[d];
    hi[d] = static_cast<int>(std::min<long long>(m_points[d] - 1, 1LL * lo[d] + m_width[d] - 1));
  }
}

int PieceGrid::findPoint(const int* point) const {
  if (m_dim == 0 || m_cell_start.empty()) return -1;
  size_t cell = 0;
  for (int d = 0; d < m_dim; ++d) {
    if (point[d] < 0 || point[d] >= m_points[d]) return -1;
    cell += (point[d] >> m_shift[d]) * m_stride[d];
  }
  for (const uint32_t* it = cellBegin(cell); it != cellEnd(cell); ++it) {
    const int* blh = &m_lohi[static_cast<size_t>(*it) * 2 * m_dim];
    bool in = true;
    for (int d = 0; d < m_dim && in; ++d) in = point[d] >= blh[2 * d] && point[d] <= blh[2 * d + 1];
    if (in) return static_cast<int>(*it);
  }
  return -1;
}

double PieceGrid::cellsOverlapping(const int* lo, const int* hi) const {
  double n = 1;
  for (int d = 0; d < m_dim; ++d) {
    int l = std::max(lo[d], 0);
    int h = std::min(hi[d], m_points[d] - 1);
    if (l > h) return 0;
    n *= (h >> m_shift[d]) - (l >> m_shift[d]) + 1;
  }
  return n;
}
