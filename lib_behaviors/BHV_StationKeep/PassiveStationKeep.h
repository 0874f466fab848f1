// The passive, low-energy station-keeping mode (guide §35.5): drift while HIBERNATING
// until the range to the station point exceeds the hibernation radius, then SEEKING_STATION
// until the inner radius is reached or progress toward the point goes stale.
#pragma once

#include <deque>
#include <string>
#include <utility>

class PassiveStationKeep {
 public:
  enum class Mode { SeekingStation, Hibernating };
  // "SEEKING_STATION" or "HIBERNATING", the values of PSKEEP_MODE.
  static std::string modeName(Mode mode);

  // The length of the range history the progress criteria compare across.
  static constexpr double kHistorySecs = 10;

  // A new activation starts by seeking the station, with no history.
  void reset();
  // One iteration at `time` (seconds) with the vehicle at `range` from the station point.
  Mode update(double time, double range, double inner_radius, double hibernation_radius);
  Mode mode() const { return m_mode; }

 private:
  void enterSeeking();
  // Latest range minus the range kHistorySecs ago; false while the history is shorter.
  bool rangeChange(double& change) const;

  Mode m_mode = Mode::SeekingStation;
  bool m_initial_progress = false;
  std::deque<std::pair<double, double>> m_history;  // (time, range), oldest first
};
