#include "CruiseSpeed.h"

#include <cmath>

#include "MBUtils.h"

std::optional<bool> CruiseSpeed::setParam(const std::string& param, const std::string& value) {
  if (param == "speed") {
    double speed = 0;
    if (!setNonNegDoubleOnString(speed, value) || !std::isfinite(speed)) return false;
    m_speed = speed;
    return true;
  }
  if (param == "speed_alt") return setDoubleOnString(m_alt, value);
  if (param == "use_alt_speed") return setBooleanOnString(m_use_alt, value);
  return std::nullopt;
}
