#include "Relay.h"

std::optional<double> Relay::iterate() {
  if (!m_armed) return std::nullopt;
  m_armed = false;
  return ++m_posts;
}
