// The command a Run line starts (essentials.md §3.4): which program, and the argument
// vector `PROG MISSIONFILE MOOSNAME EXTRA...` (or its InhibitMOOSParams / xterm forms).
#pragma once

#include <string>
#include <vector>

#include "AntlerConfig.h"

struct ChildCommand {
  std::string program;            // what to execute
  std::vector<std::string> args;  // arguments after the program name
};

// The program as the Run line's PATH option and ExecutablePath name it, before any
// search: `DIR/PROCNAME`, bare `PROCNAME` for PATH=SYSTEM, else ExecutablePath + PROCNAME.
std::string programName(const AntlerLaunch& launch, const AntlerConfig& config);

// `program` is the (located) program to run; `mission_file` what Antler itself runs on.
ChildCommand childCommand(const AntlerLaunch& launch, const std::string& program,
                          const std::string& mission_file);

// The same command inside a new xterm. `launch_counter` staggers the windows down the
// screen as the original does.
ChildCommand xtermCommand(const AntlerLaunch& launch, const std::string& program,
                          const std::string& mission_file, int launch_counter);
