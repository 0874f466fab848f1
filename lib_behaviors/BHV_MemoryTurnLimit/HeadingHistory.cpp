#include "HeadingHistory.h"

#include <cmath>

namespace {
constexpr double kPi = 3.14159265358979323846;
}

void HeadingHistory::add(double time, double heading) {
  m_headings.emplace_back(time, heading);
  while (!m_headings.empty() && time - m_headings.front().first > m_memory_time)
    m_headings.pop_front();
}

std::optional<double> HeadingHistory::average() const {
  double s = 0;
  double c = 0;
  for (const auto& [time, heading] : m_headings) {
    s += std::sin(heading * kPi / 180);
    c += std::cos(heading * kPi / 180);
  }
  if (std::hypot(s, c) < 1e-9) return std::nullopt;
  double avg = std::atan2(s, c) * 180 / kPi;
  if (avg < 0) avg += 360;
  // 359.99999 from rounding is 0.
  return avg >= 360 - 1e-9 ? 0 : avg;
}
