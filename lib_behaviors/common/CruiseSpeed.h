// The `speed`, `speed_alt` and `use_alt_speed` parameters the transit behaviors share
// (guide §23.1, §26.3.4-26.3.5): another app can switch to the alternative speed and back
// without knowing the normal one.
#pragma once

#include <optional>
#include <string>

class CruiseSpeed {
 public:
  // nullopt when `param` (lower case) is none of the three; else whether `value` was good.
  std::optional<bool> setParam(const std::string& param, const std::string& value);
  // speed_alt while use_alt_speed is true and speed_alt is set (non-negative), else speed.
  double get() const { return (m_use_alt && m_alt >= 0) ? m_alt : m_speed; }
  // The `speed` parameter itself, whatever the alternative: what the original's $[SPEED]
  // macro and its efficiency measure use.
  double configured() const { return m_speed; }

 private:
  double m_speed = 0;
  double m_alt = -1;  // -1: not set
  bool m_use_alt = false;
};
