// A replay in progress (docs/uplayback.md): takes the log's entries from a PlaybackReader
// when the PlaybackClock says they are due and hands them to `post` (one batch at a time,
// `post_time` first with the batch's log time: PLAYBACK_DB_TIME), obeys commands (pause,
// step, speed, seek), and ends after the end time or the log. No sockets, no clock of its
// own: the caller passes the wall time, so tests drive it exactly.
#pragma once

#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "PlaybackClock.h"
#include "PlaybackCommand.h"
#include "PlaybackReader.h"

struct PlaybackOptions {
  double speed = 1;                                         // x real time; 0 = as fast as possible
  double start = -std::numeric_limits<double>::infinity();  // log time to start from
  std::optional<double> end;                                // log time to stop after
  bool paused = false;                                      // start paused
};

class PlaybackSession {
 public:
  using Post = std::function<void(const PlaybackEntry&)>;
  using PostTime = std::function<void(double log_time)>;
  PlaybackSession(PlaybackReader& reader, PlaybackOptions options, Post post, PostTime post_time,
                  double wall);

  // Posts everything due at `wall`; returns when the next entry is due (+inf while paused or
  // when done).
  double advance(double wall);
  void command(const PlaybackCommand& c, double wall);

  bool done() const { return done_; }
  bool paused() const { return clock_.paused(); }
  double speed() const { return clock_.speed(); }
  // The log time replay has reached (the last batch posted).
  double position() const { return position_; }
  uint64_t posted() const { return posted_; }

 private:
  void postBatch(double upto, bool one_instant);

  PlaybackReader& reader_;
  PlaybackOptions options_;
  Post post_;
  PostTime post_time_;
  PlaybackClock clock_;
  double position_ = 0;
  uint64_t posted_ = 0;
  bool step_ = false;
  bool done_ = false;
  std::vector<PlaybackEntry> batch_;
};
