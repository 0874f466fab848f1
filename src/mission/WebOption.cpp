#include "WebOption.h"

#include <ostream>

bool answerWebOption(int argc, char* argv[], const std::string& app, std::ostream& out) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--web" || arg == "-w") {
      out << "Documentation: https://oceanai.mit.edu/ivpman/apps/" << app << "\n";
      return true;
    }
  }
  return false;
}

void printWebOptionHelp(std::ostream& out) {
  out << "  --web, -w\n      Show where the documentation is.\n";
}
