// Search structures derived from a PDMap's pieces.
#pragma once

#include <vector>

#include "IvPBox.h"
#include "PieceGrid.h"

// Built once per function (by whoever creates it) so that every solve can reuse it: the
// grid over the pieces, the pieces' bounds and weights in flat arrays, each piece's maximum
// and minimum, and for each grid cell the maximum and minimum the function reaches inside
// it (the solver's upper bounds for a function over a region).
class PieceIndex {
 public:
  PieceIndex(const std::vector<int>& points, const std::vector<IvPBox>& boxes);

  const PieceGrid& grid() const { return m_grid; }
  int dim() const { return m_dim; }
  // lo0, hi0, lo1, hi1, ... of piece i.
  const int* lohi(int i) const { return &m_lohi[static_cast<size_t>(i) * 2 * m_dim]; }
  // dim coefficients then the constant of piece i.
  const double* wts(int i) const { return &m_wts[static_cast<size_t>(i) * (m_dim + 1)]; }
  double pieceMax(int i) const { return m_piece_max[i]; }
  double pieceMin(int i) const { return m_piece_min[i]; }
  double cellMax(size_t c) const { return m_cell_max[c]; }
  double cellMin(size_t c) const { return m_cell_min[c]; }
  double maxVal() const { return m_max; }
  // True when every piece has the index's dimension and lies inside the domain.
  bool boundsOK() const { return m_bounds_ok; }
  double minVal() const { return m_min; }

 private:
  int m_dim;
  PieceGrid m_grid;
  std::vector<int> m_lohi;
  std::vector<double> m_wts;
  std::vector<double> m_piece_max, m_piece_min;
  std::vector<double> m_cell_max, m_cell_min;
  double m_max = 0, m_min = 0;
  bool m_bounds_ok = true;
};
