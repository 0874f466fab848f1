#include "UtterQueue.h"

#include <algorithm>

bool UtterQueue::push(Utterance u) {
  if (m_items.size() >= m_max) return false;
  if (u.top) {
    m_items.push_front(std::move(u));
    return true;
  }
  // After every top request and every request of the same or a higher priority.
  auto it = std::find_if(m_items.begin(), m_items.end(),
                         [&](const Utterance& q) { return !q.top && q.priority < u.priority; });
  m_items.insert(it, std::move(u));
  return true;
}

std::optional<Utterance> UtterQueue::pop() {
  if (m_items.empty()) return std::nullopt;
  Utterance u = std::move(m_items.front());
  m_items.pop_front();
  return u;
}
