#include "SkewEstimator.h"

void SkewEstimator::reset(double welcome_skew, bool correction_on) {
  enabled_ = correction_on;
  skew_ = correction_on ? welcome_skew : 0;
}

double SkewEstimator::addSample(double request, double db_time, double reply) {
  if (!enabled_) return skew_;
  double measured = db_time - (request + reply) / 2;
  skew_ = skew_ == 0 ? measured : 0.9 * skew_ + 0.1 * measured;
  return skew_;
}
