// uPokeDB: poke the MOOSDB from the command line (users guide ch. 56).
#include <algorithm>
#include <iostream>
#include <vector>

#include "PokeCommandLine.h"
#include "PokeDB.h"

int main(int argc, char* argv[]) {
  PokeCommandLine cl = PokeCommandLine::parse(std::vector<std::string>(argv + 1, argv + argc));
  for (const std::string& p : cl.problems) std::cerr << "uPokeDB: " << p << "\n";
  if (!cl.problems.empty()) return 1;

  std::vector<std::string> args = cl.framework_args;
  const bool info_only = std::find_if(args.begin(), args.end(), [](const std::string& a) {
                           return a == "-h" || a == "--help" || a == "-e" || a == "--example" ||
                                  a == "-i" || a == "--interface" || a == "-v" || a == "--version";
                         }) != args.end();
  if (!info_only && cl.pokes.empty()) {
    std::cerr << "uPokeDB: nothing to poke (give VAR=value pairs; see --help)\n";
    return 1;
  }
  if (!info_only && cl.needsPrompt()) promptForServer(cl.server, std::cin, std::cout);

  std::vector<std::string> full = {argv[0]};
  for (const std::string& a : cl.frameworkArgs()) full.push_back(a);
  std::vector<char*> cargs;
  for (std::string& a : full) cargs.push_back(a.data());
  cargs.push_back(nullptr);

  PokeDB app(cl.pokes);
  int rc = app.Main(static_cast<int>(full.size()), cargs.data(), "uPokeDB");
  return app.Failed() ? 1 : rc;
}
