#include "IvPBox.h"

#include <algorithm>

IvPBox::IvPBox(int dim) : m_dim(std::max(dim, 0)), m_pts(2 * m_dim, 0), m_wts(m_dim + 1, 0.0) {}

void IvPBox::setPTS(int d, int low, int high) {
  if (d < 0 || d >= m_dim) return;
  m_pts[2 * d] = low;
  m_pts[2 * d + 1] = high;
}

double IvPBox::volume() const {
  double v = 1;
  for (int d = 0; d < m_dim; ++d) v *= std::max(0, extent(d));
  return v;
}

bool IvPBox::isPoint() const {
  for (int d = 0; d < m_dim; ++d)
    if (m_pts[2 * d] != m_pts[2 * d + 1]) return false;
  return true;
}

void IvPBox::setWTS(const std::vector<double>& wts) {
  for (int i = 0; i <= m_dim && i < static_cast<int>(wts.size()); ++i) m_wts[i] = wts[i];
}

bool IvPBox::contains(const int* point) const {
  for (int d = 0; d < m_dim; ++d)
    if (point[d] < m_pts[2 * d] || point[d] > m_pts[2 * d + 1]) return false;
  return true;
}

bool IvPBox::intersects(const IvPBox& other) const {
  if (other.m_dim != m_dim) return false;
  for (int d = 0; d < m_dim; ++d)
    if (m_pts[2 * d] > other.m_pts[2 * d + 1] || m_pts[2 * d + 1] < other.m_pts[2 * d])
      return false;
  return true;
}

bool IvPBox::intersect(const IvPBox& other) {
  if (!intersects(other)) return false;
  for (int d = 0; d < m_dim; ++d) {
    m_pts[2 * d] = std::max(m_pts[2 * d], other.m_pts[2 * d]);
    m_pts[2 * d + 1] = std::min(m_pts[2 * d + 1], other.m_pts[2 * d + 1]);
  }
  return true;
}

double IvPBox::ptVal(const int* point) const {
  double v = m_wts[m_dim];
  for (int d = 0; d < m_dim; ++d) v += m_wts[d] * point[d];
  return v;
}

double IvPBox::maxVal() const {
  double v = m_wts[m_dim];
  for (int d = 0; d < m_dim; ++d) v += m_wts[d] * (m_wts[d] > 0 ? m_pts[2 * d + 1] : m_pts[2 * d]);
  return v;
}

double IvPBox::minVal() const {
  double v = m_wts[m_dim];
  for (int d = 0; d < m_dim; ++d) v += m_wts[d] * (m_wts[d] < 0 ? m_pts[2 * d + 1] : m_pts[2 * d]);
  return v;
}

std::vector<int> IvPBox::maxPoint() const {
  std::vector<int> p(m_dim);
  for (int d = 0; d < m_dim; ++d) p[d] = m_wts[d] > 0 ? m_pts[2 * d + 1] : m_pts[2 * d];
  return p;
}
