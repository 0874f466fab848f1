// uMACView: the appcast viewer as a page (users guide 90.2, docs/umacview.md).
#include <string>
#include <vector>

#include "SessionName.h"
#include "UMACView.h"

int main(int argc, char* argv[]) {
  std::vector<std::string> args(argv, argv + argc);
  nameSessionUnlessNamed(args, "uMACView", 9999);  // several viewers may watch one DB
  std::vector<char*> cargs;
  for (std::string& a : args) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  UMACView app;
  return app.Main(static_cast<int>(args.size()), cargs.data(), "uMACView");
}
