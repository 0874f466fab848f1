#include "RateMeter.h"

#include <algorithm>

void RateMeter::event(double now) {
  if (m_first < 0) m_first = now;
  m_times.push_back(now);
  forget(now);
}

void RateMeter::forget(double now) {
  while (!m_times.empty() && m_times.front() <= now - m_window) m_times.pop_front();
}

double RateMeter::rate(double now) {
  forget(now);
  const double span = std::min(m_window, now - m_first);
  if (m_first < 0 || span <= 0 || m_times.size() < 2) return 0;
  return m_times.size() / span;
}
