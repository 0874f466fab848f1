// The processes of this machine as /proc shows them: id, parent, owner, state, working
// folder, program and arguments. Processes that vanish while being read, or whose folder
// and program cannot be read, are skipped or left with those fields empty.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

struct ProcessInfo {
  pid_t pid = 0;
  pid_t ppid = 0;
  uid_t uid = 0;
  char state = '?';  // 'Z' for a zombie: it has exited, only its parent has not reaped it
  std::string cwd;   // working folder
  std::string exe;   // the program file
  std::vector<std::string> argv;
};

// `proc_root` is "/proc" except in tests.
std::vector<ProcessInfo> readProcessTable(const std::string& proc_root = "/proc");
// One process, if it is there.
bool readProcess(const std::string& proc_root, pid_t pid, ProcessInfo& info);
