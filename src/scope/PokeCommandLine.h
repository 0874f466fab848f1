// uPokeDB's command line (users guide 56.2-56.4): an optional mission file, one or more
// variable-value pairs, host and port options; the rest (--help, --alias=, --moos_*...) is
// the app framework's.
#pragma once

#include <string>
#include <vector>

#include "PokeRequest.h"
#include "ServerAddress.h"

struct PokeCommandLine {
  std::string mission_file;
  std::vector<PokeRequest> pokes;
  ServerAddress server;
  std::vector<std::string> framework_args;  // in order, the mission file included
  std::vector<std::string> problems;        // unusable arguments, one message each

  // `args` excludes the program name.
  static PokeCommandLine parse(const std::vector<std::string>& args);

  // Neither a mission file nor both host and port: the user is asked (56.4).
  bool needsPrompt() const;
  // The framework arguments with the server address added.
  std::vector<std::string> frameworkArgs() const;
};
