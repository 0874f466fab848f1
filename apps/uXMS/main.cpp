// uXMS: scope the MOOSDB from the console (users guide ch. 53).
#include <iostream>
#include <random>
#include <vector>

#include "MissionFile.h"
#include "ServerAddress.h"
#include "XMS.h"
#include "XMSCommandLine.h"

namespace {

// Several scopes may watch one DB, and the DB refuses a name twice, so an unaliased uXMS
// registers as uXMS_<0-999> (53.8).
std::string randomName() {
  std::random_device rd;
  return "uXMS_" + std::to_string(std::uniform_int_distribution<int>(0, 999)(rd));
}

}  // namespace

int main(int argc, char* argv[]) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  std::optional<MissionFile> mission;
  for (const std::string& a : args)
    if (isMissionFileName(a)) {
      std::string error;
      mission = MissionFile::load(a, error);
    }
  XMSCommandLine cl = XMSCommandLine::parse(
      args, [&](const std::string& name) { return mission && mission->hasBlock(name); });
  for (const std::string& p : cl.problems) std::cerr << "uXMS: " << p << "\n";
  if (!cl.problems.empty()) return 1;
  if (!cl.infoOnly() && cl.needsPrompt()) promptForServer(cl.server, std::cin, std::cout);

  const bool named = !cl.alias.empty() && cl.alias != "uXMS";
  std::vector<std::string> full = {argv[0]};
  for (const std::string& a : cl.frameworkArgs(named ? "" : randomName())) full.push_back(a);
  std::vector<char*> cargs;
  for (std::string& a : full) cargs.push_back(a.data());
  cargs.push_back(nullptr);

  XMS app(std::move(cl));
  return app.Main(static_cast<int>(full.size()), cargs.data(), "uXMS");
}
