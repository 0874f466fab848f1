// pDeadManPost's heartbeat condition (users guide 59.4-59.5), free of MOOS: times are
// given by the caller. The condition fails once max_noheart seconds pass without a
// heartbeat; it is in effect from start-up (active_at_start, the default) or from the
// first heartbeat. Then the deadflags are due:
//   once   - a single time, never again, whatever heartbeats come later;
//   repeat - on every check until a heartbeat arrives (the timer then starts over);
//   reset  - a single time, then the timer starts over as if a heartbeat had come, so each
//            further silence of max_noheart posts again.
#pragma once

#include <optional>
#include <string>

enum class PostPolicy { Once, Repeat, Reset };
// "once" / "repeat" / "reset" (case-insensitive); nothing otherwise.
std::optional<PostPolicy> parsePostPolicy(const std::string& text);
std::string postPolicyText(PostPolicy p);

class DeadManTimer {
 public:
  void configure(double max_noheart, bool active_at_start, PostPolicy policy);
  void start(double now);  // the app's start-up
  void heartbeat(double now);
  // True when the deadflags are to be posted now (then counted as one posting).
  bool check(double now);

  bool active() const { return m_active; }
  // Seconds since the last heartbeat (or start), nothing while not in effect.
  std::optional<double> elapsed(double now) const;
  // Seconds left before the condition fails (0 once failed), nothing while not in effect.
  std::optional<double> remaining(double now) const;
  unsigned heartbeats() const { return m_heartbeats; }
  unsigned postings() const { return m_postings; }
  double maxNoHeart() const { return m_max_noheart; }
  bool activeAtStart() const { return m_active_at_start; }
  PostPolicy policy() const { return m_policy; }

 private:
  double m_max_noheart = 10;
  bool m_active_at_start = true;
  PostPolicy m_policy = PostPolicy::Once;

  bool m_active = false;
  double m_since = 0;    // time the current silence began
  bool m_fired = false;  // posted at least once (what ends "once")
  unsigned m_heartbeats = 0;
  unsigned m_postings = 0;
};
