// Where the station is (guide §35.2, §35.3): a fixed `station_pt`, or with
// `center_activate` the vehicle's position on entering the running state, drifting with
// the vehicle for `swing_time` seconds before it becomes fixed.
#pragma once

#include <optional>
#include <utility>

class StationPoint {
 public:
  void setFixed(double x, double y) { m_fixed = std::make_pair(x, y); }
  // `station_pt = present_position`: the next update() fixes the point where the vehicle is.
  void requestPresentPosition() { m_take_present = true; }
  // Switching it on takes the vehicle's position at the next update, as an activation does.
  void setCenterActivate(bool v);
  // Clipped to [0, 60] seconds.
  void setSwingTime(double secs);
  double swingTime() const { return m_swing_time; }

  // The behavior has (re-)entered the running state: the next update() takes the
  // center-activated point and starts the swing time.
  void activate() { m_center.reset(); }
  // The station point at `time` with ownship at (osx, osy); nullopt when neither a fixed
  // point nor center activation gives one.
  std::optional<std::pair<double, double>> update(double time, double osx, double osy);

 private:
  std::optional<std::pair<double, double>> m_fixed;
  bool m_take_present = false;
  bool m_center_activate = false;
  double m_swing_time = 0;

  double m_activate_time = 0;  // of the center-activated point
  // The center-activated point of this activation, unset until its first update.
  std::optional<std::pair<double, double>> m_center;
};
