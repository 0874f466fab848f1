// pHelmIvP: the IvP Helm. Usage: pHelmIvP file.moos [file.bhv]... [--alias=NAME]
#include <string>
#include <vector>

#include "HelmIvP.h"
#include "MBUtils.h"

int main(int argc, char* argv[]) {
  HelmIvP app;
  // Behavior files may come in any position; the rest is the standard MOOS command line,
  // which would otherwise take a second positional argument for the app's alias.
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i > 0 && strEnds(arg, ".bhv")) {
      app.addBehaviorFile(arg);
    } else {
      rest.push_back(argv[i]);
    }
  }
  rest.push_back(nullptr);
  return app.Main(static_cast<int>(rest.size()) - 1, rest.data(), "pHelmIvP");
}
