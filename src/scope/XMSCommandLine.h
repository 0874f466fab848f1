// uXMS's command line (users guide 53.5, Listing 83). Options override the mission file's
// settings; other plain arguments are variables to scope. `--reports=N` (ours) writes N
// reports and exits, for scripts and tests.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ScopeSettings.h"
#include "ServerAddress.h"

struct XMSCommandLine {
  std::string mission_file;
  std::string alias;  // --alias=, or pAntler's run name as the second argument
  ServerAddress server;
  bool clean = false;  // --clean: the mission file's var and source lines are ignored
  std::optional<unsigned> reports;
  std::vector<std::string> framework_args;  // --help, --moos_*...; mission file first
  std::vector<std::string> problems;

  // `args` excludes the program name. `is_block_name` says whether the mission file has a
  // ProcessConfig block of that name: a second argument that does (or starts with "uXMS") is
  // pAntler's run alias, not a variable.
  static XMSCommandLine parse(const std::vector<std::string>& args,
                              const std::function<bool(const std::string&)>& is_block_name);

  // Applies the options to settings read from the mission file.
  void apply(ScopeSettings& settings) const;
  bool needsPrompt() const { return mission_file.empty() && (!server.host || !server.port); }
  // True if only --help/--example/--interface/--version was asked for.
  bool infoOnly() const;
  // The framework's arguments with the server address and `moos_name` added.
  std::vector<std::string> frameworkArgs(const std::string& moos_name) const;

 private:
  std::vector<std::function<void(ScopeSettings&)>> edits_;
  bool takeOption(const std::string& arg);
};
