#include "TerminalColor.h"

#include "MBUtils.h"

const std::vector<std::string>& colorNames() {
  static const std::vector<std::string> names = {"red", "green", "blue", "cyan", "magenta"};
  return names;
}

std::optional<std::string> colorCode(const std::string& name) {
  static const char* const codes[] = {"\033[31m", "\033[32m", "\033[34m", "\033[36m", "\033[35m"};
  const std::string lower = tolower(stripBlankEnds(name));
  for (size_t i = 0; i < colorNames().size(); ++i)
    if (colorNames()[i] == lower) return std::string(codes[i]);
  return std::nullopt;
}
