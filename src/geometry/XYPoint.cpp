#include "XYPoint.h"

#include "MBUtils.h"
#include "SnapValue.h"

void XYPoint::set_vertex(double x, double y, double z) {
  m_x = x;
  m_y = y;
  m_z = z;
  m_valid = true;
}

void XYPoint::apply_snap(double snap) {
  m_x = snapValue(m_x, snap);
  m_y = snapValue(m_y, snap);
  m_z = snapValue(m_z, snap);
}

void XYPoint::clear() { *this = XYPoint(); }

std::string XYPoint::get_spec(int precision) const {
  std::string s = "x=" + doubleToStringX(m_x, precision) + ",y=" + doubleToStringX(m_y, precision);
  if (m_z != 0) s += ",z=" + doubleToStringX(m_z, precision);
  return s + get_spec_common();
}
