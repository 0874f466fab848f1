// One `Log = VAR @ PERIOD [NOSYNC] [MONITOR]` request (essentials.md §4.2), from the pLogger
// block or from a run-time LOG_REQUEST command.
#pragma once

#include <optional>
#include <string>

struct LogRequest {
  std::string var;
  double period = 2.0;   // least MOOS seconds between deliveries asked of the DB; 0 = all
  bool sync = true;      // also a column of the .slog (NOSYNC clears it)
  bool monitor = false;  // warn when the variable has not been heard of for a while
};

// Parses the value of a Log line. White space is removed first, so `X @ 0.5, NOSYNC` and
// `X@0.5,NOSYNC` are the same; the period is read like C atof (`0NOSYNC` reads 0) and the
// flags only in upper case, as the original does. Nothing, with `why`, if no variable is named.
std::optional<LogRequest> parseLogRequest(const std::string& value, std::string& why);
