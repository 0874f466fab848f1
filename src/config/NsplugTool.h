// The nsplug program as a function (essentials.md §2.1, §2.2): command line, macro
// sources, the output-file checks and the exit status. Lives in the library so the
// golden tests drive exactly what the program does.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

struct NsplugIo {
  std::ostream& out;              // every message goes here (stdout in the program)
  std::function<int()> read_key;  // one key press, -1 at end of input
  bool colour = false;            // ANSI colours for warnings
};

// `args` excludes the program name. Returns the exit status.
int runNsplug(const std::vector<std::string>& args, NsplugIo io);
