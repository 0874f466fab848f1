// uQueryDB: waits until a running mission's MOOSDB satisfies logic conditions (exit 0), or
// a fail condition holds or time runs out (exit 1). docs/uquerydb.md.
#include <string>
#include <vector>

#include "AppCommandLine.h"
#include "MBUtils.h"
#include "UQueryDB.h"

int main(int argc, char* argv[]) {
  // --host= and --port= (as uPokeDB takes them) name the MOOSDB for scripts without a file.
  std::vector<std::string> args(argv, argv + argc);
  for (std::string& a : args) {
    if (strBegins(a, "--host=")) a = "--moos_host=" + a.substr(7);
    if (strBegins(a, "--port=")) a = "--moos_port=" + a.substr(7);
  }
  std::vector<char*> cargs;
  for (std::string& a : args) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  UQueryDB app;
  const int rc = app.Main(argc, cargs.data(), "uQueryDB");
  const AppCommandLine cl = AppCommandLine::parse(argc, cargs.data());
  if (cl.help || cl.example || cl.interface || cl.version) return rc;
  if (auto outcome = app.exitCode()) return *outcome;
  return rc != 0 ? UQueryDB::kCouldNotRun : UQueryDB::kInterrupted;
}
