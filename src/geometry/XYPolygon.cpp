#include "XYPolygon.h"

#include <cmath>

#include "AngleUtils.h"
#include "GeomUtils.h"

void XYPolygon::get_edge(unsigned int i, double& x1, double& y1, double& x2, double& y2) const {
  const unsigned int n = size();
  if (n == 0) return;
  i %= n;
  const unsigned int j = (i + 1) % n;
  x1 = m_vx[i];
  y1 = m_vy[i];
  x2 = m_vx[j];
  y2 = m_vy[j];
}

double XYPolygon::signed_area() const {
  double a = 0;
  const size_t n = m_vx.size();
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    a += m_vx[i] * m_vy[j] - m_vx[j] * m_vy[i];
  }
  return a / 2;
}

double XYPolygon::area() const { return std::fabs(signed_area()); }
bool XYPolygon::is_clockwise() const { return signed_area() < 0; }

double XYPolygon::perimeter() const {
  if (size() < 2) return 0;
  return length() + distPointToPoint(m_vx.back(), m_vy.back(), m_vx.front(), m_vy.front());
}

bool XYPolygon::is_simple() const {
  const unsigned int n = size();
  if (n < 3 || area() <= 0) return false;
  for (unsigned int i = 0; i < n; ++i) {
    for (unsigned int j = i + 1; j < n; ++j) {
      // Neighbouring edges share a vertex by construction; only other pairs must not meet.
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;
      double a1, b1, a2, b2, c1, d1, c2, d2;
      get_edge(i, a1, b1, a2, b2);
      get_edge(j, c1, d1, c2, d2);
      if (segmentsCross(a1, b1, a2, b2, c1, d1, c2, d2)) return false;
    }
  }
  return true;
}

bool XYPolygon::is_convex() const {
  const unsigned int n = size();
  if (n < 3 || area() <= 0) return false;
  // Every turn has the same sign and the turns add up to one full revolution, which also
  // rules out star shapes whose turns all agree.
  int sign = 0;
  double turning = 0;
  for (unsigned int i = 0; i < n; ++i) {
    const unsigned int a = i;
    const unsigned int b = (i + 1) % n;
    const unsigned int c = (i + 2) % n;
    const double cross = signedArea2(m_vx[a], m_vy[a], m_vx[b], m_vy[b], m_vx[c], m_vy[c]);
    if (std::fabs(cross) > 1e-9) {
      const int s = (cross > 0) ? 1 : -1;
      if (sign != 0 && s != sign) return false;
      sign = s;
    }
    if (distPointToPoint(m_vx[a], m_vy[a], m_vx[b], m_vy[b]) > 0 &&
        distPointToPoint(m_vx[b], m_vy[b], m_vx[c], m_vy[c]) > 0)
      turning += angleDiff(relAng(m_vx[a], m_vy[a], m_vx[b], m_vy[b]),
                           relAng(m_vx[b], m_vy[b], m_vx[c], m_vy[c]));
  }
  return std::fabs(turning - 360.0) < 1e-6;
}

bool XYPolygon::contains(double x, double y) const {
  const unsigned int n = size();
  if (n < 3) return false;
  bool inside = false;
  for (unsigned int i = 0; i < n; ++i) {
    double x1, y1, x2, y2;
    get_edge(i, x1, y1, x2, y2);
    if (distPointToSeg(x1, y1, x2, y2, x, y) < 1e-9) return true;
    if ((y1 > y) != (y2 > y)) {
      const double xc = x1 + (y - y1) * (x2 - x1) / (y2 - y1);
      if (x < xc) inside = !inside;
    }
  }
  return inside;
}

bool XYPolygon::contains(const XYPolygon& other) const {
  if (other.size() == 0) return false;
  for (unsigned int i = 0; i < other.size(); ++i)
    if (!contains(other.get_vx(i), other.get_vy(i))) return false;
  // For a non-convex container an edge of the other may still leave and re-enter.
  for (unsigned int i = 0; i < other.edge_count(); ++i) {
    double x1, y1, x2, y2;
    other.get_edge(i, x1, y1, x2, y2);
    const double mx = (x1 + x2) / 2;
    const double my = (y1 + y2) / 2;
    if (!contains(mx, my)) return false;
  }
  return true;
}

bool XYPolygon::intersects(const XYPolygon& other) const {
  if (size() == 0 || other.size() == 0) return false;
  for (unsigned int i = 0; i < edge_count(); ++i) {
    double x1, y1, x2, y2;
    get_edge(i, x1, y1, x2, y2);
    for (unsigned int j = 0; j < other.edge_count(); ++j) {
      double x3, y3, x4, y4;
      other.get_edge(j, x3, y3, x4, y4);
      if (segmentsCross(x1, y1, x2, y2, x3, y3, x4, y4)) return true;
    }
  }
  return contains(other.get_vx(0), other.get_vy(0)) || other.contains(m_vx[0], m_vy[0]);
}

double XYPolygon::dist_to_poly(double x, double y) const {
  if (size() == 0) return -1;
  if (contains(x, y)) return 0;
  if (size() == 1) return distPointToPoint(x, y, m_vx[0], m_vy[0]);
  double best = -1;
  for (unsigned int i = 0; i < edge_count(); ++i) {
    double x1, y1, x2, y2;
    get_edge(i, x1, y1, x2, y2);
    const double d = distPointToSeg(x1, y1, x2, y2, x, y);
    if (best < 0 || d < best) best = d;
  }
  return best;
}

double XYPolygon::dist_to_poly(double x, double y, double ang) const {
  double best = -1;
  for (unsigned int i = 0; i < edge_count(); ++i) {
    double x1, y1, x2, y2;
    get_edge(i, x1, y1, x2, y2);
    const double d = distPointToSeg(x1, y1, x2, y2, x, y, ang);
    if (d >= 0 && (best < 0 || d < best)) best = d;
  }
  return best;
}

bool XYPolygon::seg_intercepts(double x1, double y1, double x2, double y2) const {
  if (contains(x1, y1) || contains(x2, y2)) return true;
  for (unsigned int i = 0; i < edge_count(); ++i) {
    double a1, b1, a2, b2;
    get_edge(i, a1, b1, a2, b2);
    if (segmentsCross(x1, y1, x2, y2, a1, b1, a2, b2)) return true;
  }
  return false;
}

void XYPolygon::closest_point_on_poly(double x, double y, double& rx, double& ry) const {
  double best = -1;
  if (size() == 1) {
    rx = m_vx[0];
    ry = m_vy[0];
    return;
  }
  for (unsigned int i = 0; i < edge_count(); ++i) {
    double x1, y1, x2, y2, px, py;
    get_edge(i, x1, y1, x2, y2);
    perpSegIntPt(x1, y1, x2, y2, x, y, px, py);
    const double d = distPointToPoint(x, y, px, py);
    if (best < 0 || d < best) {
      best = d;
      rx = px;
      ry = py;
    }
  }
}

double XYPolygon::get_centroid_x() const {
  const double a = signed_area();
  if (std::fabs(a) < 1e-12) return get_avg_x();
  double cx = 0;
  const size_t n = m_vx.size();
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    cx += (m_vx[i] + m_vx[j]) * (m_vx[i] * m_vy[j] - m_vx[j] * m_vy[i]);
  }
  return cx / (6 * a);
}

double XYPolygon::get_centroid_y() const {
  const double a = signed_area();
  if (std::fabs(a) < 1e-12) return get_avg_y();
  double cy = 0;
  const size_t n = m_vx.size();
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    cy += (m_vy[i] + m_vy[j]) * (m_vx[i] * m_vy[j] - m_vx[j] * m_vy[i]);
  }
  return cy / (6 * a);
}
