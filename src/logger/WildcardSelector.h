// Decides where a variable met through wildcard logging goes (essentials.md §4.3): into the
// .alog when the accept list is empty or matches it and no omit pattern does; otherwise into
// the .xlog with WildCardExclusionLog, else nowhere. Patterns use the MOOSDB's `*`/`?`
// matching, case-sensitive. MISSION_FILE is always ignored, even with WildCardExclusionLog.
#pragma once

#include <string>
#include <unordered_map>
#include <vector>

enum class WildcardRoute { Log, Exclude, Ignore };

class WildcardSelector {
 public:
  // Comma-separated lists; each call adds to what was given before.
  void addAcceptPatterns(const std::string& list);
  void addOmitPatterns(const std::string& list);
  void setExclusionLog(bool on) {
    exclusion_log_ = on;
    decided_.clear();
  }

  const std::vector<std::string>& acceptPatterns() const { return accept_; }
  const std::vector<std::string>& omitPatterns() const { return omit_; }
  bool exclusionLog() const { return exclusion_log_; }

  // The decision for `var`, remembered so each name is matched against the lists once;
  // `first` (if given) tells whether this was the first time `var` was seen.
  WildcardRoute route(const std::string& var, bool* first = nullptr);

 private:
  WildcardRoute classify(const std::string& var) const;
  std::vector<std::string> accept_;
  std::vector<std::string> omit_{"MISSION_FILE"};
  bool exclusion_log_ = false;
  std::unordered_map<std::string, WildcardRoute> decided_;
};
