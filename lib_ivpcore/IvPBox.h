// One piece of a piecewise-linear function.
#pragma once

#include <vector>

// A rectilinear box of domain point indices, inclusive on both ends, carrying the linear
// interior function value(p) = wt(0)*p_0 + ... + wt(dim-1)*p_{dim-1} + wt(dim), where p_d is
// the point *index* on dimension d (not its native value). Index coordinates keep the
// solver's arithmetic exact on the grid and independent of the domain's units.
class IvPBox {
 public:
  explicit IvPBox(int dim = 0);

  int getDim() const { return m_dim; }
  void setPTS(int d, int low, int high);
  // bound 0 is the low end, 1 the high end.
  int pt(int d, int bound) const { return m_pts[2 * d + bound]; }
  // Number of points along dimension d.
  int extent(int d) const { return m_pts[2 * d + 1] - m_pts[2 * d] + 1; }
  double volume() const;
  bool isPoint() const;

  // Interior function coefficients; i in [0, dim], i == dim is the constant term.
  double wt(int i) const { return m_wts[i]; }
  void setWT(int i, double value) { m_wts[i] = value; }
  void setWTS(const std::vector<double>& wts);
  const std::vector<double>& getWTS() const { return m_wts; }

  bool contains(const int* point) const;
  bool intersects(const IvPBox& other) const;
  // Shrinks this box to its intersection with `other`; returns false (box unchanged) when
  // they do not meet. The interior function is kept.
  bool intersect(const IvPBox& other);

  double ptVal(const int* point) const;
  // Extremes of the interior function over the box, and a corner that attains the maximum
  // (ties go to the low end, so the choice is deterministic).
  double maxVal() const;
  double minVal() const;
  std::vector<int> maxPoint() const;

  bool operator==(const IvPBox& other) const {
    return m_dim == other.m_dim && m_pts == other.m_pts && m_wts == other.m_wts;
  }

 private:
  int m_dim;
  std::vector<int> m_pts;     // lo0, hi0, lo1, hi1, ...
  std::vector<double> m_wts;  // dim coefficients then the constant
};
