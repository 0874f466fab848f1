// uPlayback's command line (docs/uplayback.md).
#pragma once

#include <optional>
#include <string>

#include "PlaybackReader.h"
#include "PlaybackSession.h"

struct PlaybackCommandLine {
  std::string alog;
  std::string mission;  // a .moos file for ServerHost/ServerPort, optional
  std::string host = "localhost";
  int port = 9000;
  bool port_given = false;
  std::string name = "uPlayback";
  PlaybackOptions options;
  PlaybackFilter filter;
  bool log_stamps = false;  // stamp with the log's own MOOS time, not the current
  bool quiet = false;
  bool help = false;
  bool version = false;
  // Nothing, with `error`, on a bad command line.
  static std::optional<PlaybackCommandLine> parse(const std::vector<std::string>& args,
                                                  std::string& error);
};

extern const char* const kPlaybackHelp;
