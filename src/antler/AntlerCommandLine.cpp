#include "AntlerCommandLine.h"

#include <sstream>

#include "MBUtils.h"

AntlerCommandLine AntlerCommandLine::parse(const std::vector<std::string>& args) {
  AntlerCommandLine cl;
  std::vector<std::string> positional;
  for (const std::string& a : args) {
    // The original has no help or version switch (it reads them as a mission file or a
    // bad overload); answering them costs nothing.
    if (a == "-h" || a == "--help" || a == "-v" || a == "--version") {
      cl.mode = (a == "-h" || a == "--help") ? Mode::Help : Mode::Version;
      return cl;
    }
    if (!strBegins(a, "--")) {
      positional.push_back(a);
    } else if (MOOSStrCmp(a, "--quiet")) {
      cl.quiet = true;
    } else if (MOOSStrCmp(a, "--terse")) {
      cl.terse = true;
    } else if (size_t eq = a.find('='); eq != std::string::npos) {
      cl.overloads.emplace_back(a.substr(2, eq - 2), a.substr(eq + 1));
    } else {
      cl.mode = Mode::Error;
      cl.error = "error incomplete overloading of parameter  " + a +
                 "=value (are there extraneous whitespaces?)";
      return cl;
    }
  }
  if (positional.size() == 1) {
    cl.mode = Mode::Primary;
    cl.mission_file = positional[0];
  } else if (positional.size() == 2) {
    cl.mode = Mode::Filtered;
    cl.mission_file = positional[0];
    // Split at white space only: "P1,P2" is one name, as in the original.
    std::istringstream names(positional[1]);
    for (std::string n; names >> n;) cl.filter.push_back(n);
  } else if (positional.size() == 3) {
    cl.mode = Mode::Drone;
    cl.db_host = positional[0];
    cl.db_port = positional[1];
    cl.antler_name = positional[2];
  }
  return cl;
}
