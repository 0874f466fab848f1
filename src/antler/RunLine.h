// One `Run = PROCNAME [@ OPTION=VALUE, ...] [~ MOOSNAME]` line of the ANTLER block
// (essentials.md §3.4).
#pragma once

#include <optional>
#include <string>
#include <vector>

struct RunLine {
  std::string program;    // PROCNAME as written (may hold a directory)
  std::string moos_name;  // the `~` alias, or the last part of PROCNAME
  bool new_console = false;
  bool inhibit_moos_params = false;  // non-MOOS program: no mission file, no name
  std::string path;                  // `PATH=` option: a directory, "SYSTEM", or "" if absent
  std::string extra_params;  // `ExtraProcessParams=`: name of the block parameter holding them
  std::string xconfig;       // `XConfig=`: name of the block parameter with xterm arguments
  std::string antler_id;     // `AntlerID=`: drone that should run it (distributed Antler)
  int line = 0;
};

struct RunLineParse {
  std::optional<RunLine> run;         // nothing if the line cannot be launched
  std::vector<std::string> problems;  // why not, or what looks wrong
};

// `value` is the text after `Run =`; all white space is removed before parsing, as in
// the original, so names and values cannot contain spaces.
RunLineParse parseRunLine(const std::string& value, int line);
