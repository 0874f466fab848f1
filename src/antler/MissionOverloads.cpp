#include "MissionOverloads.h"

#include <sstream>

#include "MBUtils.h"

namespace {

const MissionOverload* findOverload(const std::string& line,
                                    const std::vector<MissionOverload>& overloads) {
  std::string trimmed = stripBlankEnds(line);
  if (trimmed.empty() || strBegins(trimmed, "//")) return nullptr;
  size_t eq = line.find('=');
  if (eq == std::string::npos) return nullptr;
  std::string name = removeWhite(line.substr(0, eq));
  const MissionOverload* found = nullptr;
  for (const MissionOverload& o : overloads)
    if (o.first == name) found = &o;
  return found;
}

}  // namespace

std::string applyOverloads(const std::string& mission_text,
                           const std::vector<MissionOverload>& overloads) {
  std::istringstream in(mission_text);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (const MissionOverload* o = findOverload(line, overloads)) {
      out += "//----  Next Line was commented and replaced with a command line overload ---- //\n";
      out += "//" + line + "    (default)\n";
      out += o->first + " = " + o->second + "\n";
    } else {
      out += line + "\n";
    }
  }
  return out + "\n";
}
