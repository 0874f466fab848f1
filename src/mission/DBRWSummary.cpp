#include "DBRWSummary.h"

#include "MBUtils.h"

namespace {

std::vector<std::string> names(const std::string& joined) {
  std::vector<std::string> out;
  for (const std::string& n : parseString(joined, ':')) {
    const std::string name = stripBlankEnds(n);
    if (!name.empty()) out.push_back(name);
  }
  return out;
}

}  // namespace

std::vector<AppReadWrite> parseDBRWSummary(const std::string& summary) {
  std::vector<AppReadWrite> apps;
  for (std::string entry : parseString(summary, ',')) {
    const std::string app = stripBlankEnds(biteString(entry, '='));
    if (app.empty()) continue;
    const std::string subs = biteString(entry, '&');
    apps.push_back({app, names(subs), names(entry)});
  }
  return apps;
}
