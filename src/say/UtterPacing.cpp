#include "UtterPacing.h"

#include "MBUtils.h"

std::optional<IntervalPolicy> parseIntervalPolicy(const std::string& text) {
  const std::string t = tolower(stripBlankEnds(text));
  if (t == "from_start") return IntervalPolicy::FromStart;
  if (t == "from_end") return IntervalPolicy::FromEnd;
  return std::nullopt;
}

std::string intervalPolicyText(IntervalPolicy p) {
  return p == IntervalPolicy::FromStart ? "from_start" : "from_end";
}

bool UtterPacing::ready(double now) const {
  if (m_busy) return false;
  const std::optional<double>& mark =
      m_policy == IntervalPolicy::FromStart ? m_last_start : m_last_end;
  return !mark || now - *mark >= m_min;
}

void UtterPacing::started(double now) {
  m_busy = true;
  m_last_start = now;
}

void UtterPacing::ended(double now) {
  m_busy = false;
  m_last_end = now;
}
