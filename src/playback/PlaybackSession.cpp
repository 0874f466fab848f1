#include "PlaybackSession.h"

#include <algorithm>
#include <cmath>

PlaybackSession::PlaybackSession(PlaybackReader& reader, PlaybackOptions options, Post post,
                                 PostTime post_time, double wall)
    : reader_(reader), options_(options), post_(std::move(post)), post_time_(std::move(post_time)) {
  if (std::isfinite(options_.start)) reader_.seek(options_.start);
  // The log's clock starts at the first entry to play, or the start asked for.
  const std::optional<double> first = reader_.peekTime();
  position_ = std::isfinite(options_.start) ? options_.start : first.value_or(0);
  clock_.start(position_, wall, options_.speed);
  if (options_.paused) clock_.pause(wall);
  if (!first) done_ = true;
}

void PlaybackSession::postBatch(double upto, bool one_instant) {
  std::optional<double> t = reader_.peekTime();
  if (one_instant && t) upto = *t;
  // A bounded batch: at full speed everything is due, and the next call takes the rest.
  constexpr size_t kMaxBatch = 10000;
  batch_.clear();
  while ((t = reader_.peekTime()) && *t <= upto && batch_.size() < kMaxBatch) {
    if (options_.end && *t > *options_.end) break;
    batch_.emplace_back();
    reader_.next(batch_.back());
  }
  if (!batch_.empty()) {
    // The batch's log time first, as the original's PLAYBACK_DB_TIME: its latest entry's.
    position_ = std::max(position_, batch_.back().time);
    post_time_(position_);
    for (const PlaybackEntry& e : batch_) post_(e);
    posted_ += batch_.size();
  }
  const std::optional<double> rest = reader_.peekTime();
  if (!rest || (options_.end && *rest > *options_.end)) done_ = true;
}

double PlaybackSession::advance(double wall) {
  if (done_) return std::numeric_limits<double>::infinity();
  if (step_) {
    step_ = false;
    postBatch(0, true);
  } else if (!clock_.paused()) {
    postBatch(clock_.logNow(wall), false);
  }
  if (done_ || clock_.paused()) return std::numeric_limits<double>::infinity();
  const std::optional<double> next = reader_.peekTime();
  return next ? clock_.wallAt(*next, wall) : std::numeric_limits<double>::infinity();
}

void PlaybackSession::command(const PlaybackCommand& c, double wall) {
  using K = PlaybackCommand::Kind;
  switch (c.kind) {
    case K::Pause:
      clock_.seek(position_, wall);
      clock_.pause(wall);
      break;
    case K::Resume:
      clock_.seek(position_, wall);
      clock_.resume(wall);
      break;
    case K::Toggle:
      command({clock_.paused() ? K::Resume : K::Pause, 0}, wall);
      break;
    case K::Step:
      clock_.seek(position_, wall);
      clock_.pause(wall);
      step_ = true;
      break;
    case K::Speed:
      clock_.setSpeed(c.value, wall);
      break;
    case K::Faster:
      clock_.setSpeed(clock_.speed() > 0 ? clock_.speed() * 2 : 0, wall);
      break;
    case K::Slower:
      clock_.setSpeed(clock_.speed() > 0 ? clock_.speed() / 2 : 1, wall);
      break;
    case K::Seek:
      reader_.seek(c.value);
      position_ = c.value;
      clock_.seek(c.value, wall);
      done_ = !reader_.peekTime();
      break;
    case K::Quit:
      done_ = true;
      break;
  }
}
