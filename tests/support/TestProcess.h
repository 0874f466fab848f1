// A program under test, run as a child process (tests/integration, tests/bench).
//
//   moos::test::TestProcess db("MOOSDB", {"--moos_port=0"});   // $MOOSIVP_BIN/MOOSDB
//   if (!db.waitForOutput("listening on port", 5)) ...          // condition, not a sleep
//   std::string text = db.output();                              // everything printed so far
//
// stdout and stderr go to files in a private temporary folder (outputPath()/errorPath()),
// so nothing blocks on a full pipe. The child leads its own process group; the destructor
// sends SIGTERM to the group, waits up to 3 s, then SIGKILLs and reaps, and removes the
// folder. Programs named without a '/' are looked up in $MOOSIVP_BIN (falling back to
// ./bin); a path is used as is.
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace moos::test {

class TestProcess {
 public:
  // `env` entries are "NAME=value", added to (or replacing in) the inherited environment.
  // Throws std::runtime_error if the program cannot be started.
  TestProcess(const std::string& program, const std::vector<std::string>& args,
              const std::vector<std::string>& env = {});
  ~TestProcess();
  TestProcess(const TestProcess&) = delete;
  TestProcess& operator=(const TestProcess&) = delete;

  pid_t pid() const { return pid_; }

  // Waits until stdout (or stderr) contains `needle`, up to `timeout_s` seconds, or until
  // the process exits. Returns whether it was seen.
  bool waitForOutput(const std::string& needle, double timeout_s, bool on_stderr = false);
  std::string output() const;       // stdout so far
  std::string errorOutput() const;  // stderr so far
  const std::string& outputPath() const { return out_path_; }
  const std::string& errorPath() const { return err_path_; }

  // True while the child has not exited (reaps it if it has).
  bool running();
  // Waits up to `timeout_s` for the child to exit; returns its wait status (as from
  // waitpid) or nothing on time-out.
  std::optional<int> waitExit(double timeout_s);
  // Sends `signal` to the child's process group, then waits as waitExit(), SIGKILLing on
  // time-out; returns the wait status.
  int stop(int signal = 15, double timeout_s = 3.0);

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
  std::string dir_;
  std::string out_path_;
  std::string err_path_;
};

// Path of a program in $MOOSIVP_BIN.
std::string binaryPath(const std::string& program);

// CPU seconds (user + system) process `pid` has used so far, from /proc (0 once it is gone),
// for benchmarks that report a program's load.
double cpuSeconds(pid_t pid);

}  // namespace moos::test
