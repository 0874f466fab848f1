#include "PokeCommandLine.h"

#include "MBUtils.h"

PokeCommandLine PokeCommandLine::parse(const std::vector<std::string>& args) {
  PokeCommandLine cl;
  for (const std::string& arg : args) {
    std::string bad;
    if (isMissionFileName(arg)) {
      cl.mission_file = arg;
      cl.framework_args.push_back(arg);
    } else if (takeServerOption(arg, cl.server, bad)) {
      if (!bad.empty()) cl.problems.push_back(bad);
    } else if (auto poke = PokeRequest::parse(arg)) {
      cl.pokes.push_back(*poke);
    } else if (!strBegins(arg, "-") && strContains(arg, "=")) {
      cl.problems.push_back("not a VAR=value pair: " + arg);
    } else {
      cl.framework_args.push_back(arg);
    }
  }
  return cl;
}

bool PokeCommandLine::needsPrompt() const {
  return mission_file.empty() && (!server.host || !server.port);
}

std::vector<std::string> PokeCommandLine::frameworkArgs() const {
  std::vector<std::string> out = framework_args;
  if (server.host) out.push_back(hostArgument(*server.host));
  if (server.port) out.push_back(portArgument(*server.port));
  return out;
}
