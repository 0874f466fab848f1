#include "XYSegList.h"

#include <algorithm>
#include <cmath>

#include "AngleUtils.h"
#include "GeomUtils.h"
#include "MBUtils.h"
#include "SnapValue.h"

void XYSegList::add_vertex(double x, double y, double z) {
  m_vx.push_back(x);
  m_vy.push_back(y);
  m_vz.push_back(z);
}

bool XYSegList::alter_vertex(unsigned int i, double x, double y, double z) {
  if (i >= m_vx.size()) return false;
  m_vx[i] = x;
  m_vy[i] = y;
  m_vz[i] = z;
  return true;
}

bool XYSegList::delete_vertex(unsigned int i) {
  if (i >= m_vx.size()) return false;
  m_vx.erase(m_vx.begin() + i);
  m_vy.erase(m_vy.begin() + i);
  m_vz.erase(m_vz.begin() + i);
  return true;
}

bool XYSegList::insert_vertex(unsigned int i, double x, double y, double z) {
  if (i > m_vx.size()) return false;
  m_vx.insert(m_vx.begin() + i, x);
  m_vy.insert(m_vy.begin() + i, y);
  m_vz.insert(m_vz.begin() + i, z);
  return true;
}

void XYSegList::clear() {
  m_vx.clear();
  m_vy.clear();
  m_vz.clear();
}

void XYSegList::shift_horz(double d) {
  for (double& x : m_vx) x += d;
}

void XYSegList::shift_vert(double d) {
  for (double& y : m_vy) y += d;
}

void XYSegList::rotate(double degs, double cx, double cy) {
  // Clockwise (compass) rotation; written as a matrix so that 0 degrees is exact.
  const double c = std::cos(degToRadians(degs));
  const double s = std::sin(degToRadians(degs));
  for (size_t i = 0; i < m_vx.size(); ++i) {
    const double dx = m_vx[i] - cx;
    const double dy = m_vy[i] - cy;
    m_vx[i] = cx + dx * c + dy * s;
    m_vy[i] = cy - dx * s + dy * c;
  }
}

void XYSegList::reverse() {
  std::reverse(m_vx.begin(), m_vx.end());
  std::reverse(m_vy.begin(), m_vy.end());
  std::reverse(m_vz.begin(), m_vz.end());
}

void XYSegList::apply_snap(double snap) {
  for (size_t i = 0; i < m_vx.size(); ++i) {
    m_vx[i] = snapValue(m_vx[i], snap);
    m_vy[i] = snapValue(m_vy[i], snap);
  }
}

XYPoint XYSegList::get_point(unsigned int i) const {
  if (i >= m_vx.size()) return XYPoint();
  return XYPoint(m_vx[i], m_vy[i], m_vz[i]);
}

double XYSegList::get_min_x() const {
  return m_vx.empty() ? 0 : *std::min_element(m_vx.begin(), m_vx.end());
}
double XYSegList::get_max_x() const {
  return m_vx.empty() ? 0 : *std::max_element(m_vx.begin(), m_vx.end());
}
double XYSegList::get_min_y() const {
  return m_vy.empty() ? 0 : *std::min_element(m_vy.begin(), m_vy.end());
}
double XYSegList::get_max_y() const {
  return m_vy.empty() ? 0 : *std::max_element(m_vy.begin(), m_vy.end());
}
double XYSegList::get_center_x() const { return (get_min_x() + get_max_x()) / 2; }
double XYSegList::get_center_y() const { return (get_min_y() + get_max_y()) / 2; }

double XYSegList::get_avg_x() const {
  if (m_vx.empty()) return 0;
  double s = 0;
  for (double x : m_vx) s += x;
  return s / static_cast<double>(m_vx.size());
}

double XYSegList::get_avg_y() const {
  if (m_vy.empty()) return 0;
  double s = 0;
  for (double y : m_vy) s += y;
  return s / static_cast<double>(m_vy.size());
}

double XYSegList::length() const {
  double total = 0;
  for (size_t i = 1; i < m_vx.size(); ++i)
    total += distPointToPoint(m_vx[i - 1], m_vy[i - 1], m_vx[i], m_vy[i]);
  return total;
}

double XYSegList::dist_to_point(double x, double y) const {
  if (m_vx.empty()) return -1;
  if (m_vx.size() == 1) return distPointToPoint(x, y, m_vx[0], m_vy[0]);
  double best = -1;
  for (size_t i = 1; i < m_vx.size(); ++i) {
    const double d = distPointToSeg(m_vx[i - 1], m_vy[i - 1], m_vx[i], m_vy[i], x, y);
    if (best < 0 || d < best) best = d;
  }
  return best;
}

unsigned int XYSegList::closest_vertex(double x, double y) const {
  unsigned int best_i = 0;
  double best = -1;
  for (unsigned int i = 0; i < size(); ++i) {
    const double d = distPointToPoint(x, y, m_vx[i], m_vy[i]);
    if (best < 0 || d < best) {
      best = d;
      best_i = i;
    }
  }
  return best_i;
}

unsigned int XYSegList::closest_segment(double x, double y) const {
  unsigned int best_i = 0;
  double best = -1;
  for (unsigned int i = 1; i < size(); ++i) {
    const double d = distPointToSeg(m_vx[i - 1], m_vy[i - 1], m_vx[i], m_vy[i], x, y);
    if (best < 0 || d < best) {
      best = d;
      best_i = i - 1;
    }
  }
  return best_i;
}

bool XYSegList::segs_cross(double x1, double y1, double x2, double y2) const {
  for (size_t i = 1; i < m_vx.size(); ++i)
    if (segmentsCross(m_vx[i - 1], m_vy[i - 1], m_vx[i], m_vy[i], x1, y1, x2, y2)) return true;
  return false;
}

std::string XYSegList::get_spec_pts(int precision) const {
  bool any_z = false;
  for (double z : m_vz)
    if (z != 0) any_z = true;
  std::string s = "pts={";
  for (size_t i = 0; i < m_vx.size(); ++i) {
    if (i > 0) s += ":";
    s += doubleToStringX(m_vx[i], precision) + "," + doubleToStringX(m_vy[i], precision);
    if (any_z) s += "," + doubleToStringX(m_vz[i], precision);
  }
  return s + "}";
}

std::string XYSegList::get_spec(int precision) const {
  return get_spec_pts(precision) + get_spec_common();
}
