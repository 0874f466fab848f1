// What one matrix run came to (docs/pmissionmatrix.md), read from what it left behind: the
// launch's exit status and last line (ours: "... grade=pass finish=evaluated"), pMissionEval's
// report file (its last line's key=value columns), and the run's .alog files (the last value
// of each result variable, and the simulated time: the latest log time).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

struct RunOutcome {
  // pass | fail (graded, or never finished) | finished (ended as asked, nothing grades it) |
  // timeout (stopped by the matrix) | error (could not start, interrupted)
  std::string status = "error";
  std::string grade = "none";  // pass | fail | none
  std::string finish;          // evaluated, timed_out, finished, ... ("" unknown)
  int exit_code = -1;
  std::optional<double> sim_time;                           // seconds of mission
  double wall_time = 0;                                     // real seconds
  std::vector<std::pair<std::string, std::string>> report;  // the report file's last line
  std::map<std::string, std::string> vars;                  // result variables' last values
  std::string note;                                         // why an error, briefly
};

// The result variables read from the logs whatever the options say.
extern const std::vector<std::string> kMatrixResultVars;

// `run_dir`: the run's folder; `output`: what the launch printed (its last line's grade= and
// finish=); `timed_out`: the matrix stopped it. Variables: kMatrixResultVars, `more_vars`.
RunOutcome readOutcome(const std::string& run_dir, const std::string& output, int exit_code,
                       bool timed_out, double wall_time, const std::vector<std::string>& more_vars);

// "key=value key=value" tokens of a report line, in order.
std::vector<std::pair<std::string, std::string>> reportColumns(const std::string& line);
