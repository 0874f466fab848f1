// What a person or a script tells a replay (docs/uplayback.md), typed on uPlayback's terminal
// or posted to PLAYBACK_CMD: pause, resume, toggle (p, space), step (s: the next instant of
// the log, then paused), speed=X (+ and - double and halve), seek=T (log seconds), quit (q).
#pragma once

#include <optional>
#include <string>

struct PlaybackCommand {
  enum class Kind { Pause, Resume, Toggle, Step, Speed, Faster, Slower, Seek, Quit };
  Kind kind = Kind::Pause;
  double value = 0;  // Speed, Seek
  // Nothing for text that is no command.
  static std::optional<PlaybackCommand> parse(const std::string& text);
};
