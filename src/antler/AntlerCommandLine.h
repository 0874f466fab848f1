// pAntler's command line (essentials.md §3.1): positional arguments choose the mode once
// every `--` argument is taken out; `--NAME=VALUE` overloads a mission-file line.
#pragma once

#include <string>
#include <utility>
#include <vector>

struct AntlerCommandLine {
  enum class Mode { Primary, Filtered, Drone, Usage, Help, Version, Error };

  Mode mode = Mode::Usage;
  std::string mission_file;
  std::vector<std::string> filter;            // MOOS names of the filtered form
  std::string db_host, db_port, antler_name;  // drone form
  bool quiet = false;
  bool terse = false;
  std::vector<std::pair<std::string, std::string>> overloads;  // in command-line order
  std::string error;                                           // for Mode::Error

  // True if Antler must write and run on the `<FILE>++` copy (any `--` argument).
  bool needsMissionCopy() const { return quiet || terse || !overloads.empty(); }

  // `args` excludes the program name.
  static AntlerCommandLine parse(const std::vector<std::string>& args);
};
