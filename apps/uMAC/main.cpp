// uMAC: the terminal appcast viewer (users guide 90.3).
#include <iostream>
#include <string>
#include <vector>

#include "AppCommandLine.h"
#include "ServerAddress.h"
#include "SessionName.h"
#include "UMAC.h"

int main(int argc, char* argv[]) {
  std::vector<std::string> args = {argv[0]};
  ServerAddress server;
  bool has_mission = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    std::string bad;
    if (takeServerOption(arg, server, bad)) {
      if (!bad.empty()) {
        std::cerr << "uMAC: " << bad << "\n";
        return 1;
      }
      continue;
    }
    has_mission = has_mission || isMissionFileName(arg);
    args.push_back(arg);
  }
  const AppCommandLine cl = AppCommandLine::parse(args);
  const bool info = cl.help || cl.example || cl.interface || cl.version;
  if (!info && !has_mission && (!server.host || !server.port))
    promptForServer(server, std::cin, std::cout);
  if (server.host) args.push_back(hostArgument(*server.host));
  if (server.port) args.push_back(portArgument(*server.port));
  nameSessionUnlessNamed(args, "uMAC", 9999);  // several viewers may watch one DB

  std::vector<char*> cargs;
  for (std::string& a : args) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  UMAC app;
  return app.Main(static_cast<int>(args.size()), cargs.data(), "uMAC");
}
