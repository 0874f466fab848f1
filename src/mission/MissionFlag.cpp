#include "MissionFlag.h"

#include "MBUtils.h"

std::optional<MissionFlag> MissionFlag::parse(const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos) return std::nullopt;
  MissionFlag flag;
  flag.var = stripBlankEnds(text.substr(0, eq));
  if (flag.var.empty() || strContainsWhite(flag.var)) return std::nullopt;
  const std::string value = stripBlankEnds(text.substr(eq + 1));
  flag.quoted = isQuoted(value);
  flag.value = flag.quoted ? stripQuotes(value) : value;
  return flag;
}

std::optional<double> MissionFlag::numberValue(const std::string& expanded_value) const {
  double number = 0;
  if (quoted || !isNumber(expanded_value, false) || !setDoubleOnString(number, expanded_value))
    return std::nullopt;
  return number;
}
