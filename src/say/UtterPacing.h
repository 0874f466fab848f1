// When iSay may start the next utterance (users guide 64.2, 64.5): never while the last one
// is still being spoken, and not before min_utter_interval seconds have passed since the
// last one ended (interval_policy from_end, the default) or began (from_start).
#pragma once

#include <optional>
#include <string>

enum class IntervalPolicy { FromStart, FromEnd };
std::optional<IntervalPolicy> parseIntervalPolicy(const std::string& text);
std::string intervalPolicyText(IntervalPolicy p);

class UtterPacing {
 public:
  void configure(double min_interval, IntervalPolicy policy) {
    m_min = min_interval;
    m_policy = policy;
  }
  bool ready(double now) const;
  void started(double now);
  void ended(double now);
  bool busy() const { return m_busy; }
  double minInterval() const { return m_min; }
  IntervalPolicy policy() const { return m_policy; }

 private:
  double m_min = 1;
  IntervalPolicy m_policy = IntervalPolicy::FromEnd;
  bool m_busy = false;
  std::optional<double> m_last_start, m_last_end;
};
