// uXMS: scope the MOOSDB from the console (users guide ch. 53).
#include <iostream>
#include <vector>

#include "MissionFile.h"
#include "ServerAddress.h"
#include "SessionName.h"
#include "XMS.h"
#include "XMSCommandLine.h"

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
  for (const std::string& a : cl.frameworkArgs(named ? "" : randomSessionName("uXMS", 999)))
    full.push_back(a);
  std::vector<char*> cargs;
  for (std::string& a : full) cargs.push_back(a.data());
  cargs.push_back(nullptr);

  XMS app(std::move(cl));
  return app.Main(static_cast<int>(full.size()), cargs.data(), "uXMS");
}
