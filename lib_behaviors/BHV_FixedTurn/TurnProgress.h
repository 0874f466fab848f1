// How far a turn has come: the degrees turned in the turn's direction (a swing back counts
// against it), which may exceed 360, and the distance sailed meanwhile, whose ratio to the
// angle in radians is the turn's radius.
#pragma once

#include <optional>

class TurnProgress {
 public:
  explicit TurnProgress(bool port = true) : m_port(port) {}
  void update(double heading, std::optional<double> x = {}, std::optional<double> y = {});
  double degrees() const { return m_degrees; }
  // Nothing until the vehicle has turned and moved.
  std::optional<double> radius() const;

 private:
  bool m_port;
  std::optional<double> m_last_heading;
  std::optional<double> m_last_x, m_last_y;
  double m_degrees = 0;
  double m_distance = 0;
};
