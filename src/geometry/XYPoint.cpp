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

std::string XYPoint::get_spec(const std::string& params) const {
  XYPoint copy = *this;
  std::string extra;
  for (const std::string& pair : parseString(params, ',')) {
    std::string value = pair;
    std::string param = biteStringX(value, '=');
    if (param.empty()) continue;
    if (!copy.set_param(param, value)) extra += "," + param + "=" + value;
  }
  return copy.get_spec() + extra;
}
