// uMACView: the appcast viewer as a page (users guide 90.2, docs/umacview.md).
#include <string>
#include <vector>

#include "AppCommandLine.h"
#include "SessionName.h"
#include "UMACView.h"

int main(int argc, char* argv[]) {
  std::vector<std::string> args(argv, argv + argc);
  const AppCommandLine cl = AppCommandLine::parse(args);
  // Several viewers may watch one DB, which refuses a name twice (90.3.1).
  if (cl.alias.empty() && !cl.options.count("moos_app_name") && !cl.variables.count("moos_name"))
    args.push_back("--moos_name=" + randomSessionName("uMACView", 9999));
  std::vector<char*> cargs;
  for (std::string& a : args) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  UMACView app;
  return app.Main(static_cast<int>(args.size()), cargs.data(), "uMACView");
}
