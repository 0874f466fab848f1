#include "PShareOutputSummary.h"

#include "MBUtils.h"

void PShareOutputSummary::parse(const std::string& summary) {
  shares_.clear();
  for (const std::string& raw : parseString(summary, ',')) {
    std::string entry = removeWhite(raw);
    const size_t arrow = entry.find("->");
    if (arrow == std::string::npos) continue;
    const std::string src = entry.substr(0, arrow);
    for (const std::string& item_raw : parseString(entry.substr(arrow + 2), '&')) {
      std::string item = removeWhite(item_raw);
      const std::string dest = biteString(item, ':');
      const size_t m = item.find("multicast_");
      const std::string route = (m != std::string::npos) ? item.substr(m) : item;
      if (!dest.empty() && !route.empty()) shares_.insert({src, dest, route});
    }
  }
}

bool PShareOutputSummary::contains(const std::string& src, const std::string& dest,
                                   const std::string& routes) const {
  bool any = false;
  for (const std::string& raw : parseString(routes, '&')) {
    const std::string route = removeWhite(raw);
    if (route.empty()) continue;
    any = true;
    if (!shares_.count({src, dest, route})) return false;
  }
  return any;
}
