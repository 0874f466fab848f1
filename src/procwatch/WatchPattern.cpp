#include "WatchPattern.h"

#include "MBUtils.h"

bool WatchPattern::matches(const std::string& proc) const {
  return prefix ? strBegins(proc, name) : proc == name;
}

std::optional<std::vector<WatchPattern>> parseWatchPatterns(const std::string& value,
                                                            bool allow_var, std::string& why) {
  std::vector<WatchPattern> out;
  for (const std::string& raw : parseString(value, ',')) {
    std::string item = stripBlankEnds(raw);
    if (item.empty()) continue;
    WatchPattern p;
    if (item.find(':') != std::string::npos) {
      p.name = stripBlankEnds(biteStringX(item, ':'));
      p.var = stripBlankEnds(item);
      if (!allow_var) return why = "expected process names only, no ':VAR'", std::nullopt;
      if (p.var.empty() || p.var.find_first_of(" \t*") != std::string::npos)
        return why = "expected process : VARIABLE, got: " + raw, std::nullopt;
    } else {
      p.name = item;
    }
    if (!p.name.empty() && p.name.back() == '*') {
      p.name.pop_back();
      p.prefix = true;
    }
    if (p.name.empty() || p.name.find_first_of(" \t*") != std::string::npos)
      return why = "expected process_name or process_prefix*, got: " + raw, std::nullopt;
    if (p.prefix && !p.var.empty())
      return why = "a presence variable needs one named process, not a pattern: " + raw,
             std::nullopt;
    out.push_back(p);
  }
  if (out.empty()) return why = "expected one or more process names", std::nullopt;
  return out;
}
