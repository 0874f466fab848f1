#include "PassiveStationKeep.h"

std::string PassiveStationKeep::modeName(Mode mode) {
  return mode == Mode::SeekingStation ? "SEEKING_STATION" : "HIBERNATING";
}

void PassiveStationKeep::reset() { enterSeeking(); }

void PassiveStationKeep::enterSeeking() {
  m_mode = Mode::SeekingStation;
  m_initial_progress = false;
  m_history.clear();
}

bool PassiveStationKeep::rangeChange(double& change) const {
  if (m_history.empty() || m_history.back().first - m_history.front().first < kHistorySecs)
    return false;
  change = m_history.back().second - m_history.front().second;
  return true;
}

PassiveStationKeep::Mode PassiveStationKeep::update(double time, double range, double inner_radius,
                                                    double hibernation_radius) {
  if (m_mode == Mode::Hibernating) {
    if (range <= hibernation_radius) return m_mode;
    enterSeeking();  // a fresh history, starting with this iteration's range
  }
  m_history.emplace_back(time, range);
  // Keep the newest entry that is at least kHistorySecs old as the comparison base.
  while (m_history.size() > 1 && time - m_history[1].first >= kHistorySecs) m_history.pop_front();

  if (range <= inner_radius) {
    m_mode = Mode::Hibernating;
    return m_mode;
  }
  double change = 0;
  if (!rangeChange(change)) return m_mode;
  // A vehicle pointed away when seeking begins opens range at first; staleness only
  // counts once the range has been seen closing over a full history.
  if (!m_initial_progress) {
    m_initial_progress = change < 0;
  } else if (change >= 0) {
    m_mode = Mode::Hibernating;
  }
  return m_mode;
}
