#include "Wormhole.h"

#include "MBUtils.h"
#include "XYFormatUtils.h"

bool Wormhole::setParam(const std::string& param, const std::string& value, std::string& why) {
  const std::string p = tolower(param);
  if (p == "madrid_poly" || p == "weber_poly") {
    XYPolygon poly = string_to_poly(value);
    if (poly.size() == 0) {
      why = "bad polygon for " + p + ": " + value;
      return false;
    }
    (p == "madrid_poly" ? m_madrid : m_weber) = poly;
    return true;
  }
  if (p == "connection") {
    if (tolower(value) != "from_madrid") {
      why = "only connection=from_madrid is implemented";
      return false;
    }
    return true;
  }
  // Declared by the guide but not implemented there either; accepted so missions load.
  if (p == "id_change" || p == "delay") return true;
  why = "unknown wormhole component: " + param;
  return false;
}

bool Wormhole::apply(double& x, double& y) {
  if (!ready()) return false;
  const bool inside = m_madrid.contains(x, y);
  const bool entered = inside && !m_was_inside;
  m_was_inside = inside;
  if (!entered) return false;
  x = x - m_madrid.get_centroid_x() + m_weber.get_centroid_x();
  y = y - m_madrid.get_centroid_y() + m_weber.get_centroid_y();
  m_was_inside = m_madrid.contains(x, y);
  return true;
}
