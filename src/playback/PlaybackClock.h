// When an entry of a replayed log is due (docs/uplayback.md): log time runs at `speed` x the
// wall clock from an anchor, stands while paused, and jumps on a seek. Speed 0 means as fast
// as possible (everything is due at once). No clock of its own: callers pass the wall time.
#pragma once

class PlaybackClock {
 public:
  // Log time `log_time` at wall time `wall`, at `speed`.
  void start(double log_time, double wall, double speed);
  // The log time reached at `wall`.
  double logNow(double wall) const;
  // The wall time at which `log_time` is reached (now or earlier when it is already due;
  // never, +inf, while paused).
  double wallAt(double log_time, double wall_now) const;

  void pause(double wall);
  void resume(double wall);
  bool paused() const { return paused_; }
  void setSpeed(double speed, double wall);
  double speed() const { return speed_; }
  void seek(double log_time, double wall);

 private:
  double anchor_log_ = 0;
  double anchor_wall_ = 0;
  double speed_ = 1;
  bool paused_ = false;
};
