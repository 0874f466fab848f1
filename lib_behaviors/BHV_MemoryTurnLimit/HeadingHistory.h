// The recent headings of the vehicle and their average (guide 34.2): what
// BHV_MemoryTurnLimit keeps its turns close to.
#pragma once

#include <deque>
#include <optional>
#include <utility>

class HeadingHistory {
 public:
  explicit HeadingHistory(double memory_time = 0) : m_memory_time(memory_time) {}
  void setMemoryTime(double secs) { m_memory_time = secs; }

  // Adds the heading seen at `time` and forgets those older than memory_time.
  void add(double time, double heading);
  void clear() { m_headings.clear(); }
  size_t size() const { return m_headings.size(); }

  // atan2 of the summed sines and cosines, in [0, 360): {350, 10} average 0 and {90, 180}
  // 135 (a plain mean would give 180 and 135). Nothing when empty, or when the headings
  // cancel out and no direction is left.
  std::optional<double> average() const;

 private:
  double m_memory_time;
  std::deque<std::pair<double, double>> m_headings;  // time, heading
};
