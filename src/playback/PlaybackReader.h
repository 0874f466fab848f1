// The entries of an .alog (or .alog.gz) to replay (docs/uplayback.md), streamed in time order
// from a given log time, filtered by variable and source. pLogger writes nearly in time order
// (the mail of one iteration comes sorted), so a window of 2 s of log time (at most 200,000
// entries) is reordered in memory rather than the whole file sorted: memory stays flat in the
// file's size. An entry older than that (a value re-sent with its old stamp) plays when read.
// Binary values (<MOOS_BINARY> references) are read from the .blog beside the log.
#pragma once

#include <cstdint>
#include <fstream>
#include <memory>
#include <optional>
#include <queue>
#include <string>
#include <vector>

#include "AlogReader.h"

struct PlaybackEntry {
  double time = 0;  // seconds after LOGSTART
  std::string var;
  std::string src;  // the publishing app
  std::string aux;  // its source_aux (a log written with LogAuxSrc), else ""
  std::string value;
  bool numeric = false;  // logged as a double (the value column reads as a number)
  double number = 0;
  bool binary = false;
  uint64_t seq = 0;  // file order, to keep ties stable
};

// Which entries play: a variable passes when no --var pattern is given or one matches, and
// no --novar pattern does; the same for sources. Patterns are MOOS wildcards (* and ?).
struct PlaybackFilter {
  std::vector<std::string> vars, novars, srcs, nosrcs;
  bool passes(const std::string& var, const std::string& src) const;
};

class PlaybackReader {
 public:
  // False, with error(), if the log cannot be read.
  bool open(const std::string& path, PlaybackFilter filter);
  // The next entry at or after the seek time, in time order; false at the end.
  bool next(PlaybackEntry& out);
  // The next entry's time without taking it.
  std::optional<double> peekTime();
  // Starts again from the first entry at or after `log_time` (reopens the file).
  bool seek(double log_time);

  std::optional<double> logStart() const { return log_start_; }
  // The latest time read so far (the end, once read through).
  double lastTime() const { return last_time_; }
  const std::string& error() const { return error_; }

 private:
  bool fill();
  bool readBinary(PlaybackEntry& e);

  struct Later {
    bool operator()(const PlaybackEntry& a, const PlaybackEntry& b) const {
      return a.time != b.time ? a.time > b.time : a.seq > b.seq;
    }
  };
  static constexpr double kWindow = 2.0;        // log seconds reordered
  static constexpr size_t kMaxWindow = 200000;  // entries held at most

  std::string path_;
  PlaybackFilter filter_;
  std::unique_ptr<AlogReader> reader_;
  std::priority_queue<PlaybackEntry, std::vector<PlaybackEntry>, Later> window_;
  double seek_ = -1e300;
  double read_upto_ = -1e300;  // latest time read from the file
  double last_time_ = 0;
  bool eof_ = false;
  uint64_t seq_ = 0;
  std::optional<double> log_start_;
  std::string error_;
  std::ifstream blog_;
  std::string blog_name_;
};
