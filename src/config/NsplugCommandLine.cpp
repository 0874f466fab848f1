#include "NsplugCommandLine.h"

#include "MBUtils.h"
#include "MacroTable.h"

NsplugCommandLine NsplugCommandLine::parse(const std::vector<std::string>& args) {
  NsplugCommandLine cl;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    size_t position = i + 1;
    if (a == "-v" || a == "--version" || a == "-version") {
      cl.action = Action::Version;
      return cl;
    }
    if (a == "-h" || a == "--help" || a == "-help") {
      cl.action = Action::Help;
      return cl;
    }
    if (a == "-m" || a == "--manual") {
      cl.action = Action::Manual;
      return cl;
    }
    if (a == "-f" || a == "--force") {
      cl.force = true;
    } else if (a == "-x" || a == "--xfile") {
      cl.xfile = true;
    } else if (strBegins(a, "--path=")) {
      for (const std::string& dir : parseString(a.substr(7), ':'))
        if (std::string d = stripBlankEnds(dir); !d.empty()) cl.path.push_back(d);
    } else if (strBegins(a, "--tag=")) {
      cl.tag = a.substr(6);
    } else if ((a == "-p" || a == "--path") && i + 1 < args.size()) {
      // The directory is not consumed: it is examined again as the next argument (and
      // normally becomes a macro too), as in the original.
      cl.path.push_back(args[i + 1]);
    } else if (a == "-s" || a == "--strict") {
      cl.strict = true;
    } else if (a == "-l" || a == "--lenient") {
      cl.lenient = true;
    } else if (a == "-i" || a == "--interactive") {
      cl.interactive = true;
    } else if (a == "-I" || a == "--impatient") {
      cl.interactive = true;
      cl.impatient = true;
    } else if (strBegins(a, "--macros=")) {
      cl.macros.push_back({true, a.substr(9), ""});
    } else if (a == "-t" || a == "--terminal") {
      cl.terminal = true;
    } else if (position == 1) {
      cl.input = a;
    } else if (position == 2) {
      cl.output = a;
    } else if (size_t eq = a.find('='); eq != std::string::npos) {
      cl.macros.push_back(
          {false, stripBlankEnds(a.substr(0, eq)), stripBlankEnds(a.substr(eq + 1))});
    } else {
      cl.macros.push_back({false, a, MacroTable::kDefinedMarker});
    }
  }
  return cl;
}
