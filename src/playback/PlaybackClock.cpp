#include "PlaybackClock.h"

#include <limits>

void PlaybackClock::start(double log_time, double wall, double speed) {
  anchor_log_ = log_time;
  anchor_wall_ = wall;
  speed_ = speed < 0 ? 0 : speed;
  paused_ = false;
}

double PlaybackClock::logNow(double wall) const {
  if (paused_) return anchor_log_;
  if (speed_ == 0) return std::numeric_limits<double>::infinity();
  return anchor_log_ + (wall - anchor_wall_) * speed_;
}

double PlaybackClock::wallAt(double log_time, double wall_now) const {
  if (paused_) return std::numeric_limits<double>::infinity();
  if (speed_ == 0 || log_time <= anchor_log_) return wall_now;
  return anchor_wall_ + (log_time - anchor_log_) / speed_;
}

void PlaybackClock::pause(double wall) {
  if (paused_) return;
  // At full speed there is no "now" in the log: it stands where replay has got to, which
  // the caller tells by seek() first.
  if (speed_ > 0) anchor_log_ = logNow(wall);
  paused_ = true;
}

void PlaybackClock::resume(double wall) {
  if (!paused_) return;
  paused_ = false;
  anchor_wall_ = wall;
}

void PlaybackClock::setSpeed(double speed, double wall) {
  if (!paused_ && speed_ > 0) anchor_log_ = logNow(wall);
  anchor_wall_ = wall;
  speed_ = speed < 0 ? 0 : speed;
}

void PlaybackClock::seek(double log_time, double wall) {
  anchor_log_ = log_time;
  anchor_wall_ = wall;
}
