#include "MissionHashOdometer.h"

#include "GeomUtils.h"
#include "MBUtils.h"

bool MissionHashOdometer::onMissionHash(const std::string& value) {
  const std::string h = tokStringParse(value, "mhash", ',', '=');
  if (h.empty()) return false;
  m_hash = h;
  return true;
}

std::optional<std::string> MissionHashOdometer::onPosition(double x, double y) {
  if (m_hash.empty()) return std::nullopt;
  if (!m_have_start) {
    m_start_x = x;
    m_start_y = y;
    m_have_start = true;
  }
  const double ext = distPointToPoint(m_start_x, m_start_y, x, y);
  if (ext > m_max_extent) m_max_extent = ext;
  const std::string post = "mhash=" + m_hash + ",ext=" + doubleToString(m_max_extent, 1);
  if (post == m_last_posted || m_max_extent == 0) return std::nullopt;
  m_last_posted = post;
  return post;
}
