// pXRelay's relay (users guide 4.8): mail on the incoming variable arms it, and the next
// iteration posts the outgoing variable once, with the number of posts made so far (1, 2,
// 3...): two relays with swapped variables keep a counter going back and forth.
#pragma once

#include <optional>

class Relay {
 public:
  void onIncoming() { m_armed = true; }
  // The value to post on this iteration, if mail came since the last one.
  std::optional<double> iterate();
  unsigned posts() const { return m_posts; }

 private:
  bool m_armed = false;
  unsigned m_posts = 0;
};
