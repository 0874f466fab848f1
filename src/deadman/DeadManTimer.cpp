#include "DeadManTimer.h"

#include <algorithm>

#include "MBUtils.h"

std::optional<PostPolicy> parsePostPolicy(const std::string& text) {
  const std::string t = tolower(stripBlankEnds(text));
  if (t == "once") return PostPolicy::Once;
  if (t == "repeat") return PostPolicy::Repeat;
  if (t == "reset") return PostPolicy::Reset;
  return std::nullopt;
}

std::string postPolicyText(PostPolicy p) {
  switch (p) {
    case PostPolicy::Once:
      return "once";
    case PostPolicy::Repeat:
      return "repeat";
    case PostPolicy::Reset:
      return "reset";
  }
  return "";
}

void DeadManTimer::configure(double max_noheart, bool active_at_start, PostPolicy policy) {
  m_max_noheart = max_noheart;
  m_active_at_start = active_at_start;
  m_policy = policy;
}

void DeadManTimer::start(double now) {
  m_active = m_active_at_start;
  m_since = now;
}

void DeadManTimer::heartbeat(double now) {
  ++m_heartbeats;
  m_active = true;
  m_since = now;
}

bool DeadManTimer::check(double now) {
  if (!m_active || now - m_since < m_max_noheart) return false;
  if (m_policy == PostPolicy::Once && m_fired) return false;
  ++m_postings;
  m_fired = true;
  if (m_policy == PostPolicy::Reset) m_since = now;
  return true;
}

std::optional<double> DeadManTimer::elapsed(double now) const {
  if (!m_active) return std::nullopt;
  return now - m_since;
}

std::optional<double> DeadManTimer::remaining(double now) const {
  if (!m_active) return std::nullopt;
  return std::max(0.0, m_max_noheart - (now - m_since));
}
