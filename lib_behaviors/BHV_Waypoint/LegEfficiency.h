// The leg-by-leg efficiency of BHV_Waypoint (`efficiency_measure = all`), as the original
// reports it: a leg runs from one waypoint arrival to the next, so the first report comes
// at the second arrival. For each leg, the straight line between the vehicle's two arrival
// positions (linear) against the distance it actually covered (odometry), and the time the
// straight line would take at the configured speed against the time the leg took; each
// efficiency is linear / actual (1 = perfect). Totals add every leg reported so far.
#pragma once

#include <optional>
#include <string>

class LegEfficiency {
 public:
  struct Measure {
    double linear_dist = 0;  // m between the two arrival positions
    double odo_dist = 0;     // m travelled
    double linear_time = 0;  // s: linear_dist at the configured speed
    double odo_time = 0;     // s the leg took
    double effDist() const { return odo_dist > 0 ? linear_dist / odo_dist : 1; }
    double effTime() const { return odo_time > 0 ? linear_time / odo_time : 1; }
    // "linear_dist=117.6, odo_dist=122, efficiency_dist=0.964, linear_time=39.2, ..."
    std::string summary() const;
  };
  struct Report {
    Measure leg;
    Measure all;
  };

  // A waypoint was reached at (x, y) at `time`, `odo` metres after the previous arrival,
  // with `speed` the configured speed. The report of the leg that ends here, if one began
  // at a previous arrival.
  std::optional<Report> arrival(double x, double y, double time, double odo, double speed);
  // The vehicle stopped being driven by the behavior: the next arrival starts a new leg.
  // Totals are kept.
  void abandonLeg() { m_started = false; }
  // Forgets everything, totals included.
  void clear() { *this = LegEfficiency(); }

 private:
  bool m_started = false;
  double m_x = 0, m_y = 0, m_time = 0;
  Measure m_all;
};
