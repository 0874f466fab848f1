#include "WildcardSelector.h"

#include <algorithm>

#include "MBUtils.h"
#include "WildcardMatch.h"

namespace {

void addPatterns(std::vector<std::string>& to, const std::string& list) {
  for (const std::string& raw : parseString(list, ',')) {
    std::string p = stripBlankEnds(raw);
    if (!p.empty() && std::find(to.begin(), to.end(), p) == to.end()) to.push_back(p);
  }
}

bool anyMatch(const std::vector<std::string>& patterns, const std::string& var) {
  return std::any_of(patterns.begin(), patterns.end(),
                     [&](const std::string& p) { return wildcardMatch(p, var); });
}

}  // namespace

void WildcardSelector::addAcceptPatterns(const std::string& list) {
  addPatterns(accept_, list);
  decided_.clear();
}

void WildcardSelector::addOmitPatterns(const std::string& list) {
  addPatterns(omit_, list);
  decided_.clear();
}

WildcardRoute WildcardSelector::classify(const std::string& var) const {
  // A distributed Antler's thinned mission (essentials.md §3.7) is never logged, not even
  // into the .xlog: it is the whole mission again, once per primary connection.
  if (var == "MISSION_FILE") return WildcardRoute::Ignore;
  const bool accepted = accept_.empty() || anyMatch(accept_, var);
  if (accepted && !anyMatch(omit_, var)) return WildcardRoute::Log;
  return exclusion_log_ ? WildcardRoute::Exclude : WildcardRoute::Ignore;
}

WildcardRoute WildcardSelector::route(const std::string& var, bool* first) {
  auto it = decided_.find(var);
  if (first) *first = it == decided_.end();
  if (it != decided_.end()) return it->second;
  const WildcardRoute r = classify(var);
  decided_.emplace(var, r);
  return r;
}
