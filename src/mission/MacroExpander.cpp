#include "MacroExpander.h"

#include <algorithm>

namespace {

// Calls `visit(start, end, name)` for each well-formed macro, `end` one past its closer.
template <typename Visit>
void forEachMacro(const std::string& text, Visit visit) {
  for (size_t i = 0; i + 1 < text.size(); ++i) {
    if (text[i] != '$' || (text[i + 1] != '[' && text[i + 1] != '{')) continue;
    const char closer = text[i + 1] == '[' ? ']' : '}';
    const size_t close = text.find(closer, i + 2);
    if (close == std::string::npos) return;
    const std::string name = text.substr(i + 2, close - i - 2);
    if (name.empty() || name.find_first_of(" \t$[{") != std::string::npos) continue;
    visit(i, close + 1, name);
    i = close;
  }
}

}  // namespace

std::string expandMacros(const std::string& text, const MacroLookup& lookup) {
  std::string out;
  size_t copied = 0;
  forEachMacro(text, [&](size_t start, size_t end, const std::string& name) {
    const std::optional<std::string> value = lookup(name);
    if (!value) return;
    out.append(text, copied, start - copied);
    out += *value;
    copied = end;
  });
  out.append(text, copied, std::string::npos);
  return out;
}

std::vector<std::string> macroNames(const std::string& text) {
  std::vector<std::string> names;
  forEachMacro(text, [&](size_t, size_t, const std::string& name) {
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  });
  return names;
}
