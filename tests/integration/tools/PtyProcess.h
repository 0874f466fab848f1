// A program run on a pseudo-terminal, for tests of interactive tools (uXMS's keys): the
// child sees a real terminal on stdin/stdout/stderr, the test types into it and reads what
// it draws. The child leads its own session; the destructor sends SIGTERM, then SIGKILL,
// and reaps it.
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

class PtyProcess {
 public:
  // Programs named without '/' are looked up in $MOOSIVP_BIN. Throws std::runtime_error if
  // the terminal or the child cannot be made.
  PtyProcess(const std::string& program, const std::vector<std::string>& args);
  ~PtyProcess();
  PtyProcess(const PtyProcess&) = delete;
  PtyProcess& operator=(const PtyProcess&) = delete;

  void type(const std::string& keys);
  // Reads until everything drawn since the last mark() contains `needle`, up to
  // `timeout_s`. Returns whether it was seen.
  bool waitForOutput(const std::string& needle, double timeout_s);
  // Reads whatever the child draws during the next `seconds`.
  void drain(double seconds);
  // Forgets what was drawn so far, so the next wait looks only at newer output.
  void mark();
  const std::string& output() const { return out_; }
  // Waits up to `timeout_s` for the child to exit; its wait status, or nothing.
  std::optional<int> waitExit(double timeout_s);

 private:
  void readFor(double timeout_s);
  int master_ = -1;
  pid_t pid_ = -1;
  std::optional<int> status_;
  std::string out_;
};
