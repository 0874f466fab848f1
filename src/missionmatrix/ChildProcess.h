// A child process in a process group of its own, started in a folder with extra
// environment, its output to a file, waited for without blocking, and stopped as a group.
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

class ChildProcess {
 public:
  // Starts argv[0] (looked up on PATH) in `cwd`; stdout and stderr go to `output_path`.
  // False, with `error`, if it cannot be started.
  bool start(const std::vector<std::string>& argv,
             const std::vector<std::pair<std::string, std::string>>& env, const std::string& cwd,
             const std::string& output_path, std::string& error);
  // Its exit code once it has ended (128 + signal for a signal), without waiting.
  std::optional<int> poll();
  // SIGTERM to its group; SIGKILL after `grace_s` if it is still there. Waits for it.
  int stop(double grace_s);
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
};
