// The command line every app accepts (essentials.md §1.6): a mission file (*.moos or
// *.moos++, last one wins), a run alias as the 2nd argument or --alias=NAME (later one wins),
// --help/-h, --example/-e, --interface/-i, --version/-v, and the core switches:
// --name=value variables (--moos_host=, --moos_port=, --moos_time_warp=, ...), the two
// space-separated options --moos_app_name N and --moos_comms_tick N, and flags
// (--moos_quiet, --moos_no_comms, ...). Unlike the reference, a switch in 2nd position is
// never taken for the alias.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

struct AppCommandLine {
  std::string program;       // argv[0]
  std::string mission_file;  // empty if none given
  std::string alias;         // empty if none given
  bool help = false;
  bool example = false;
  bool interface = false;
  bool version = false;
  std::map<std::string, std::string> variables;  // "--name=value", key without the dashes
  std::map<std::string, std::string> options;    // "--moos_app_name N", "--moos_comms_tick N"
  std::set<std::string> flags;                   // "--name" or "-x", with the dashes removed
  std::vector<std::string> free;                 // arguments no rule claimed, in order
  std::vector<std::string> args;                 // argv[1..], unchanged

  static AppCommandLine parse(int argc, const char* const argv[]);
  static AppCommandLine parse(const std::vector<std::string>& args_with_program);

  std::optional<std::string> value(const std::string& name) const;  // a --name=value
  bool flag(const std::string& name) const { return flags.count(name) != 0; }
  // --moos_time_warp=W or --MOOSTimeWarp=W, when given and valid (0 < W <= 1e6).
  std::optional<double> timeWarp() const;
};
