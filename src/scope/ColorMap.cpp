#include "ColorMap.h"

#include <algorithm>

#include "MBUtils.h"
#include "TerminalColor.h"

bool ColorMap::add(const std::string& spec) {
  std::string rest = spec;
  std::string pattern = biteStringX(rest, ',');
  std::string color = tolower(stripBlankEnds(rest));
  if (pattern.empty() || !colorCode(color)) return false;
  entries_.push_back({pattern, color});
  return true;
}

void ColorMap::addAny(const std::string& pattern) {
  const std::string p = stripBlankEnds(pattern);
  if (p.empty()) return;
  const std::vector<std::string>& names = colorNames();
  for (const std::string& name : names) {
    bool used = std::any_of(entries_.begin(), entries_.end(),
                            [&](const Entry& e) { return e.color == name; });
    if (!used) {
      entries_.push_back({p, name});
      return;
    }
  }
  entries_.push_back({p, names[entries_.size() % names.size()]});
}

std::string ColorMap::codeFor(const std::string& var, const std::string& source,
                              const std::string& community) const {
  for (const Entry& e : entries_)
    if (strContains(var, e.pattern) || strContains(source, e.pattern) ||
        strContains(community, e.pattern))
      return colorCode(e.color).value_or("");
  return "";
}
