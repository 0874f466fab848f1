#include "MacroFile.h"

#include <fstream>

#include "MBUtils.h"

void loadMacroFile(const std::string& path, MacroTable& macros, NsplugMessages& messages) {
  std::ifstream in(path);
  int index = 0;
  for (std::string raw; std::getline(in, raw); ++index) {
    std::string line = stripBlankEnds(raw);
    if (line.empty() || line[0] == '#' || strBegins(line, "//")) continue;
    std::string value = line;
    std::string name = biteStringX(value, '=');
    if (isQuoted(value)) value = stripQuotes(value);
    if (name.empty() || value.empty()) {
      messages.macroFileError(index, raw);
      continue;
    }
    MacroTable::Expansion e = macros.expand(value);
    // References still unresolved are kept and resolved when the macro is used.
    if (!e.complete) messages.undefinedMacro(0, e.text);
    std::optional<std::string> known = macros.find(name);
    if (known && *known != e.text) {
      messages.macroFileError(index, raw);
      continue;
    }
    macros.define(name, e.text);
  }
}
