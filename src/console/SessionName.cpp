#include "SessionName.h"

#include <random>

#include "AppCommandLine.h"

std::string randomSessionName(const std::string& base, int max_suffix) {
  std::random_device rd;
  return base + "_" + std::to_string(std::uniform_int_distribution<int>(0, max_suffix)(rd));
}

void nameSessionUnlessNamed(std::vector<std::string>& args, const std::string& base,
                            int max_suffix) {
  const AppCommandLine cl = AppCommandLine::parse(args);
  if (cl.alias.empty() && !cl.options.count("moos_app_name") && !cl.variables.count("moos_name"))
    args.push_back("--moos_name=" + randomSessionName(base, max_suffix));
}
