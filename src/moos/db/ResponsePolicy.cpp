#include "ResponsePolicy.h"

#include <algorithm>

#include "MBUtils.h"
#include "WildcardMatch.h"

namespace moos::db {

bool ResponsePolicy::parse(const std::string& spec, std::string& error) {
  std::vector<Entry> parsed;
  for (const std::string& raw : parseString(spec, ',')) {
    std::string item = stripBlankEnds(raw);
    if (item.empty()) continue;
    std::string pattern = "*";
    if (item.find(':') != std::string::npos) pattern = biteStringX(item, ':');
    double ms = 0;
    if (pattern.empty() || !setNonNegDoubleOnString(ms, item)) {
      error = "bad --response entry \"" + raw + "\" (expected [client_pattern:]milliseconds)";
      return false;
    }
    parsed.push_back({pattern, ms / 1000.0});
  }
  std::stable_partition(parsed.begin(), parsed.end(),
                        [](const Entry& e) { return hasWildcard(e.pattern); });
  entries_ = std::move(parsed);
  return true;
}

double ResponsePolicy::secondsFor(const std::string& client) const {
  for (const Entry& e : entries_)
    if (wildcardMatch(e.pattern, client)) return e.seconds;
  return 0;
}

}  // namespace moos::db
