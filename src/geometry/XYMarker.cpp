#include "XYMarker.h"

#include "MBUtils.h"

std::string XYMarker::get_spec(int precision) const {
  std::string s = "type=" + m_type;
  if (m_xy_set)
    s += ",x=" + doubleToStringX(m_x, precision) + ",y=" + doubleToStringX(m_y, precision);
  if (m_latlon_set) s += ",lat=" + doubleToStringX(m_lat, 8) + ",lon=" + doubleToStringX(m_lon, 8);
  s += ",width=" + doubleToStringX(m_width, precision);
  if (m_scale != 1) s += ",scale=" + doubleToStringX(m_scale, precision);
  if (!m_color.empty()) s += ",color=" + m_color;
  if (!m_secondary_color.empty()) s += ",secondary_color=" + m_secondary_color;
  // The marker's own type already leads the spec; the common part must not repeat it.
  XYObject common = *this;
  common.set_type("");
  return s + common.get_spec_common();
}
