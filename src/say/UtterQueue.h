// iSay's priority queue (users guide 64.5): higher priority first, first come first served
// among equals; `top` requests go before everything, the latest top first. At most `max`
// (100) utterances wait; a request beyond that is refused.
#pragma once

#include <list>
#include <optional>

#include "Utterance.h"

class UtterQueue {
 public:
  explicit UtterQueue(size_t max = 100) : m_max(max) {}
  bool push(Utterance u);  // false when full
  std::optional<Utterance> pop();
  size_t size() const { return m_items.size(); }
  size_t max() const { return m_max; }

 private:
  size_t m_max;
  std::list<Utterance> m_items;  // in pop order
};
