// Spatial index over the pieces of one function.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

// Buckets boxes (given as flat lo/hi index arrays) into a coarse uniform grid of cells, so
// that the boxes meeting a query box or point are found without scanning them all. Cell
// sizes follow the boxes' average extents (rounded to powers of two, so that locating a
// cell is a shift), giving about one to a few boxes per cell.
// Read-only after build(), so one grid may be queried from several threads.
class PieceGrid {
 public:
  // points: points per dimension. lohi: for each box, lo0, hi0, lo1, hi1, ... (inclusive).
  void build(const std::vector<int>& points, const std::vector<int>& lohi);

  int getDim() const { return m_dim; }
  size_t boxCount() const { return m_box_cells.size() / (m_dim ? m_dim : 1); }
  size_t cellCount() const { return m_cell_start.empty() ? 0 : m_cell_start.size() - 1; }

  // Calls fn(box) exactly once for every box that intersects [lo, hi].
  template <class Fn>
  void forEachIntersecting(const int* lo, const int* hi, Fn&& fn) const;
  // Calls fn(cell) for every cell overlapping [lo, hi].
  template <class Fn>
  void forEachCell(const int* lo, const int* hi, Fn&& fn) const;
  // Cells along dimension d, and log2 of their width in points. Cell indices run with
  // dimension 0 fastest.
  int cellsOnDim(int d) const { return m_ncells[d]; }
  int cellShift(int d) const { return m_shift[d]; }
  // Number of cells overlapping [lo, hi] (as a double: it can be large).
  double cellsOverlapping(const int* lo, const int* hi) const;
  // The boxes registered in a cell: [first, last).
  const uint32_t* cellBegin(size_t cell) const { return m_items.data() + m_cell_start[cell]; }
  const uint32_t* cellEnd(size_t cell) const { return m_items.data() + m_cell_start[cell + 1]; }
  // Lower and upper index corners of a cell.
  void cellBox(size_t cell, int* lo, int* hi) const;

  // First box containing the point, -1 when none does.
  int findPoint(const int* point) const;

 private:
  template <class Fn>
  void forEachCellCoord(const int* clo, const int* chi, Fn&& fn) const;
  // Clamps [lo, hi] to the grid and walks the cells it overlaps:
  // fn(cell, its coordinates, the coordinates of the query's first cell).
  template <class Fn>
  void forEachQueryCell(const int* lo, const int* hi, Fn&& fn) const;

  int m_dim = 0;
  std::vector<int> m_points;
  std::vector<int> m_width;   // cell width per dimension, in points: a power of two
  std::vector<int> m_shift;   // log2 of the width, so cell coordinates are shifts
  std::vector<int> m_ncells;  // cells per dimension
  std::vector<size_t> m_stride;
  std::vector<int> m_lohi;
  std::vector<int> m_box_cells;  // per box, the cell coordinate of its low corner
  std::vector<uint32_t> m_cell_start;
  std::vector<uint32_t> m_items;
};

template <class Fn>
void PieceGrid::forEachCellCoord(const int* clo, const int* chi, Fn&& fn) const {
  // Odometer over the cell coordinates in [clo, chi]; dimension 0 varies fastest.
  int c[16];
  std::vector<int> heap;
  int* cc = c;
  if (m_dim > 16) {
    heap.resize(m_dim);
    cc = heap.data();
  }
  for (int d = 0; d < m_dim; ++d) {
    if (clo[d] > chi[d]) return;
    cc[d] = clo[d];
  }
  while (true) {
    size_t cell = 0;
    for (int d = 0; d < m_dim; ++d) cell += cc[d] * m_stride[d];
    fn(cell, static_cast<const int*>(cc));
    int d = 0;
    while (d < m_dim && cc[d] == chi[d]) {
      cc[d] = clo[d];
      ++d;
    }
    if (d == m_dim) return;
    ++cc[d];
  }
}

template <class Fn>
void PieceGrid::forEachQueryCell(const int* lo, const int* hi, Fn&& fn) const {
  if (m_dim == 0 || m_cell_start.empty()) return;
  int clo[16], chi[16];
  std::vector<int> heap;
  int* pl = clo;
  int* ph = chi;
  if (m_dim > 16) {
    heap.resize(2 * m_dim);
    pl = heap.data();
    ph = heap.data() + m_dim;
  }
  for (int d = 0; d < m_dim; ++d) {
    int l = lo[d] < 0 ? 0 : lo[d];
    int h = hi[d] >= m_points[d] ? m_points[d] - 1 : hi[d];
    if (l > h) return;
    pl[d] = l >> m_shift[d];
    ph[d] = h >> m_shift[d];
  }
  forEachCellCoord(pl, ph, [&](size_t cell, const int* cc) { fn(cell, cc, pl); });
}

template <class Fn>
void PieceGrid::forEachCell(const int* lo, const int* hi, Fn&& fn) const {
  forEachQueryCell(lo, hi, [&](size_t cell, const int*, const int*) { fn(cell); });
}

template <class Fn>
void PieceGrid::forEachIntersecting(const int* lo, const int* hi, Fn&& fn) const {
  forEachQueryCell(lo, hi, [&](size_t cell, const int* cc, const int* pl) {
    for (const uint32_t* it = cellBegin(cell); it != cellEnd(cell); ++it) {
      const uint32_t b = *it;
      const int* bc = &m_box_cells[static_cast<size_t>(b) * m_dim];
      const int* blh = &m_lohi[static_cast<size_t>(b) * 2 * m_dim];
      bool report = true;
      for (int d = 0; d < m_dim && report; ++d) {
        // A box spanning several cells is reported only from the first cell it shares
        // with the query, which makes the report unique without a "seen" set.
        int ref = bc[d] > pl[d] ? bc[d] : pl[d];
        report = cc[d] == ref && blh[2 * d] <= hi[d] && blh[2 * d + 1] >= lo[d];
      }
      if (report) fn(b);
    }
  });
}
