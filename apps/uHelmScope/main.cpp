// uHelmScope: the terminal helm scope (users guide ch. 47).
#include <iostream>
#include <string>
#include <vector>

#include "SessionName.h"
#include "UHelmScope.h"

int main(int argc, char* argv[]) {
  HelmScopeCommandLine cl = HelmScopeCommandLine::parse({argv + 1, argv + argc});
  std::vector<std::string> args = {argv[0]};
  for (const std::string& a : cl.framework) args.push_back(a);
  nameSessionUnlessNamed(args, "uHelmScope", 10000);  // several scopes may watch one DB
  std::vector<char*> cargs;
  for (std::string& a : args) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  UHelmScope app(std::move(cl));
  return app.Main(static_cast<int>(args.size()), cargs.data(), "uHelmScope");
}
