// uHelmScope: the terminal helm scope (users guide ch. 47).
#include <iostream>
#include <string>
#include <vector>

#include "AppCommandLine.h"
#include "SessionName.h"
#include "UHelmScope.h"

int main(int argc, char* argv[]) {
  HelmScopeCommandLine cl = HelmScopeCommandLine::parse({argv + 1, argv + argc});
  std::vector<std::string> args = {argv[0]};
  for (const std::string& a : cl.framework) args.push_back(a);
  const AppCommandLine parsed = AppCommandLine::parse(args);
  // Several scopes may watch one DB, which refuses a name twice (47.5).
  if (parsed.alias.empty() && !parsed.options.count("moos_app_name") &&
      !parsed.variables.count("moos_name"))
    args.push_back("--moos_name=" + randomSessionName("uHelmScope", 10000));
  std::vector<char*> cargs;
  for (std::string& a : args) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  UHelmScope app(std::move(cl));
  return app.Main(static_cast<int>(args.size()), cargs.data(), "uHelmScope");
}
