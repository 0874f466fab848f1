// The leg-by-leg efficiency of BHV_Waypoint (`efficiency_measure = all`, guide ch. 23.1): for
// every leg, from where the leg started to where its waypoint was reached, how far and how
// long the vehicle travelled, and the straight-line distance between those two places as a
// percentage of the distance travelled (100 = a perfectly straight leg). Totals add up all
// legs measured so far. The guide names no formats: this is our choice (docs/helm.md).
#pragma once

class LegEfficiency {
 public:
  struct Report {
    double leg_dist = 0;   // metres travelled on the leg just finished
    double leg_time = 0;   // seconds it took
    double leg_eff = 100;  // straight-line / travelled, in percent
    double all_dist = 0;   // the same over every finished leg
    double all_time = 0;
    double all_eff = 100;
  };

  // A leg starts here (the first position the behavior runs at, or after a pause: the
  // distance covered while the behavior did not run is not counted).
  void startLeg(double x, double y, double time);
  // Drops the leg in progress; the next update() starts a new one. Totals are kept.
  void abandonLeg() { m_started = false; }
  bool legStarted() const { return m_started; }
  // One position report while the behavior runs; starts a leg if none is in progress.
  void update(double x, double y, double time);
  // The waypoint was reached at (x, y): closes the leg, adds it to the totals and starts
  // the next leg there.
  Report finishLeg(double x, double y, double time);
  // Forgets everything, totals included.
  void clear() { *this = LegEfficiency(); }

 private:
  bool m_started = false;
  double m_start_x = 0, m_start_y = 0, m_start_time = 0;
  double m_last_x = 0, m_last_y = 0;
  double m_leg_dist = 0;
  double m_all_dist = 0, m_all_time = 0, m_all_straight = 0;
};
