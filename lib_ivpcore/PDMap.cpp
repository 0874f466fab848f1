#include "PDMap.h"

#include <algorithm>
#include <limits>

PDMap::PDMap(const PDMap& other)
    : m_domain(other.m_domain), m_boxes(other.m_boxes), m_grid_element(other.m_grid_element) {
  if (other.m_index) updateGrid();
}

PDMap& PDMap::operator=(const PDMap& other) {
  if (this != &other) {
    m_domain = other.m_domain;
    m_boxes = other.m_boxes;
    m_grid_element = other.m_grid_element;
    m_index.reset();
    if (other.m_index) updateGrid();
  }
  return *this;
}

void PDMap::updateGrid() {
  const int dim = getDim();
  std::vector<int> points(dim);
  for (int d = 0; d < dim; ++d) points[d] = static_cast<int>(m_domain.getVarPoints(d));
  m_index = std::make_unique<PieceIndex>(points, m_boxes);
}

int PDMap::findPiece(const int* point) const {
  if (m_index) return m_index->grid().findPoint(point);
  for (size_t i = 0; i < m_boxes.size(); ++i)
    if (m_boxes[i].getDim() == getDim() && m_boxes[i].contains(point)) return static_cast<int>(i);
  return -1;
}

bool PDMap::evalPoint(const std::vector<int>& point, double& value) const {
  if (static_cast<int>(point.size()) != getDim()) return false;
  int i = findPiece(point.data());
  if (i < 0) return false;
  value = m_boxes[i].ptVal(point.data());
  return true;
}

double PDMap::getMinWT() const {
  if (m_index) return m_index->minVal();
  if (m_boxes.empty()) return 0;
  double v = std::numeric_limits<double>::infinity();
  for (const IvPBox& b : m_boxes) v = std::min(v, b.minVal());
  return v;
}

double PDMap::getMaxWT() const {
  if (m_index) return m_index->maxVal();
  if (m_boxes.empty()) return 0;
  double v = -std::numeric_limits<double>::infinity();
  for (const IvPBox& b : m_boxes) v = std::max(v, b.maxVal());
  return v;
}

bool PDMap::checkBounds(std::string& why) const {
  const int dim = getDim();
  if (dim == 0) {
    why = "empty domain";
    return false;
  }
  for (size_t i = 0; i < m_boxes.size(); ++i) {
    const IvPBox& b = m_boxes[i];
    if (b.getDim() != dim) {
      why = "piece " + std::to_string(i) + " has dimension " + std::to_string(b.getDim());
      return false;
    }
    for (int d = 0; d < dim; ++d)
      if (b.pt(d, 0) < 0 || b.pt(d, 0) > b.pt(d, 1) ||
          b.pt(d, 1) >= static_cast<int>(m_domain.getVarPoints(d))) {
        why = "piece " + std::to_string(i) + " is outside the domain on " + m_domain.getVarName(d);
        return false;
      }
  }
  return true;
}

bool PDMap::checkCoverage(std::string& why, double max_points) const {
  if (!checkBounds(why)) return false;
  const int dim = getDim();
  const double total = m_domain.getTotalPts();
  if (total > max_points) return true;
  std::vector<unsigned char> count(static_cast<size_t>(total), 0);
  std::vector<size_t> stride(dim, 1);
  for (int d = 1; d < dim; ++d) stride[d] = stride[d - 1] * m_domain.getVarPoints(d - 1);
  for (const IvPBox& b : m_boxes) {
    std::vector<int> p(dim);
    for (int d = 0; d < dim; ++d) p[d] = b.pt(d, 0);
    while (true) {
      size_t at = 0;
      for (int d = 0; d < dim; ++d) at += p[d] * stride[d];
      if (count[at] < 2) ++count[at];
      int d = 0;
      while (d < dim && p[d] == b.pt(d, 1)) {
        p[d] = b.pt(d, 0);
        ++d;
      }
      if (d == dim) break;
      ++p[d];
    }
  }
  for (size_t at = 0; at < count.size(); ++at)
    if (count[at] != 1) {
      why = (count[at] == 0 ? "a point is not covered (flat index "
                            : "a point is covered twice (flat index ") +
            std::to_string(at) + ")";
      return false;
    }
  return true;
}
