// The client's estimate of its clock offset to the DB (spec §8.2): seeded from the welcome,
// then smoothed from each TIMING round trip as 0.9 old + 0.1 measured.
#pragma once

class SkewEstimator {
 public:
  // Starting a connection: skew 0, then the welcome's value when correction is on.
  void reset(double welcome_skew, bool correction_on);
  // One round trip: sent at `request` (local clock), DB clock `db_time`, received at
  // `reply` (local clock). Returns the updated skew.
  double addSample(double request, double db_time, double reply);
  double skew() const { return skew_; }
  bool enabled() const { return enabled_; }

 private:
  double skew_ = 0;
  bool enabled_ = true;
};
