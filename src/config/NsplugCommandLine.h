// nsplug's command line (essentials.md §2.1): every argument is examined left to right and
// the first matching rule applies, so INPUT and OUTPUT are positions 1 and 2 and anything
// unrecognised after them is a macro.
#pragma once

#include <optional>
#include <string>
#include <vector>

struct NsplugCommandLine {
  enum class Action { Run, Version, Help, Manual };

  // A `NAME=VALUE` or bare `NAME` argument, or `--macros=FILE`, kept in command-line order
  // because a macro file sees only what was defined before it.
  struct MacroArgument {
    bool is_file = false;
    std::string name;   // macro name, or the macro file's path
    std::string value;  // the marker for a bare NAME
  };

  Action action = Action::Run;
  std::string input;
  std::string output;
  bool force = false;
  bool xfile = false;
  bool strict = false;
  bool lenient = false;
  bool interactive = false;
  bool impatient = false;
  bool terminal = false;
  std::vector<std::string> path;
  std::optional<std::string> tag;
  std::vector<MacroArgument> macros;

  // `args` excludes the program name.
  static NsplugCommandLine parse(const std::vector<std::string>& args);
};
