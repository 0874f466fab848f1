#include "XYCircle.h"

#include "GeomUtils.h"
#include "MBUtils.h"

void XYCircle::set(double x, double y, double radius) {
  m_x = x;
  m_y = y;
  set_radius(radius);
}

bool XYCircle::contains(double x, double y) const {
  return distPointToPoint(m_x, m_y, x, y) <= m_rad;
}

double XYCircle::dist_to(double x, double y) const {
  const double d = distPointToPoint(m_x, m_y, x, y) - m_rad;
  return (d < 0) ? 0 : d;
}

bool XYCircle::seg_intercepts(double x1, double y1, double x2, double y2) const {
  return distPointToSeg(x1, y1, x2, y2, m_x, m_y) <= m_rad;
}

std::string XYCircle::get_spec(int precision) const {
  std::string s = "x=" + doubleToStringX(m_x, precision) + ",y=" + doubleToStringX(m_y, precision) +
                  ",radius=" + doubleToStringX(m_rad, precision);
  if (m_draw_vertices > 0) s += ",pts=" + uintToString(m_draw_vertices);
  return s + get_spec_common();
}
