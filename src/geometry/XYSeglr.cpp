#include "XYSeglr.h"

#include "AngleUtils.h"
#include "GeomUtils.h"
#include "MBUtils.h"

void XYSeglr::set_ray_angle(double ang) { m_ray_angle = angle360(ang); }

void XYSeglr::clear() { *this = XYSeglr(); }

double XYSeglr::get_ray_base_x() const {
  if (size() == 0) return 0;
  double rx = 0;
  double ry = 0;
  projectPoint(m_ray_angle, m_ray_len, get_vx(size() - 1), get_vy(size() - 1), rx, ry);
  return rx;
}

double XYSeglr::get_ray_base_y() const {
  if (size() == 0) return 0;
  double rx = 0;
  double ry = 0;
  projectPoint(m_ray_angle, m_ray_len, get_vx(size() - 1), get_vy(size() - 1), rx, ry);
  return ry;
}

std::string XYSeglr::get_spec(int precision) const {
  std::string s =
      m_seglist.get_spec_pts(precision) + ",ray=" + doubleToStringX(m_ray_angle, precision);
  if (m_ray_len != 10) s += ",ray_len=" + doubleToStringX(m_ray_len, precision);
  if (m_head_size != 3) s += ",head_size=" + doubleToStringX(m_head_size, precision);
  return s + get_spec_common();
}
