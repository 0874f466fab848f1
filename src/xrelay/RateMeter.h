// Events per second over the last few seconds (pXRelay's <VAR>_ITER_HZ and <VAR>_POST_HZ):
// the count of events in the window ending now, over the window, or over the time since the
// first event while that is shorter.
#pragma once

#include <deque>

class RateMeter {
 public:
  explicit RateMeter(double window_s = 5) : m_window(window_s) {}
  void event(double now);
  // Events per second at `now`; 0 before two events.
  double rate(double now);

 private:
  void forget(double now);
  double m_window;
  double m_first = -1;
  std::deque<double> m_times;
};
