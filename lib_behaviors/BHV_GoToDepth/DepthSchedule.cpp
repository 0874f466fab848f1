#include "DepthSchedule.h"

#include <cmath>

#include "MBUtils.h"

bool DepthSchedule::setLevels(const std::string& spec) {
  std::vector<Level> levels;
  for (const auto& pair : parseString(spec, ':')) {
    std::string rest = pair;
    Level level;
    const std::string depth = biteStringX(rest, ',');
    if (!setNonNegDoubleOnString(level.depth, depth)) return false;
    if (!rest.empty() && !setNonNegDoubleOnString(level.hold, rest)) return false;
    levels.push_back(level);
  }
  if (levels.empty()) return false;
  m_levels = levels;
  reset();
  return true;
}

void DepthSchedule::reset() {
  m_index = 0;
  m_pass = 0;
  m_captured = false;
  m_have_prev = false;
}

DepthSchedule::Step DepthSchedule::update(double depth, double now) {
  Step step;
  if (m_levels.empty()) return step;
  const double target = m_levels[m_index].depth;
  if (!m_captured) {
    const bool near = std::fabs(depth - target) < m_capture_delta;
    const bool crossed = m_have_prev && ((m_prev_depth <= target && target <= depth) ||
                                         (depth <= target && target <= m_prev_depth));
    if (near || crossed) {
      m_captured = true;
      m_captured_at = now;
      step.captured = true;
    }
  }
  m_have_prev = true;
  m_prev_depth = depth;
  if (!m_captured || now - m_captured_at < m_levels[m_index].hold) return step;
  m_captured = false;
  if (++m_index < m_levels.size()) return step;
  m_index = 0;
  if (++m_pass <= m_repeat) return step;
  reset();
  step.finished = true;
  return step;
}
