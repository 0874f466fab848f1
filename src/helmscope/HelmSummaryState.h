// What the helm's IVPHELM_SUMMARY says, kept up to date post by post. The helm writes it
// journal style (docs/helm.md): the first post, and the one after IVPHELM_REJOURNAL, has
// every field; later ones only the fields that changed (the var= fields as one group). So a
// reader keeps every field's last value and reads the helm's state from the whole. Shared
// by uHelmScope (live) and alogview (from a log).
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

// One behavior of a summary list: "name$<UTC entered>$<updates>", or for an active one
// "name$<UTC entered>$<pwt>$<pieces>$<cpu>$<updates>$..." (older helms wrote the seconds
// spent in the state instead of the UTC time).
struct SummaryBehavior {
  std::string name;
  double since = 0;              // the second field as a number
  std::string updates;           // "good/tried" or "n/a"
  std::string pwt, pieces, cpu;  // active behaviors only
};

class HelmSummaryState {
 public:
  static const std::vector<std::string>& groups();  // "active", "running", "idle", ...

  // Applies one post; the fields it has replace the ones kept.
  void apply(const std::string& summary);
  void clear();
  bool empty() const { return fields_.empty(); }

  // The latest text of a field ("" when never posted).
  std::string field(const std::string& key) const;
  double number(const std::string& key, double fallback = 0) const;
  long iteration() const { return static_cast<long>(number("iter", -1)); }
  // The decision, one (variable, value) per domain variable; "varbalk" for no decision.
  const std::vector<std::pair<std::string, std::string>>& decision() const { return decision_; }
  // "active", "running", "idle", "disabled" or "completed".
  std::vector<SummaryBehavior> behaviors(const std::string& group) const;
  // "MODE@ACTIVE:SURVEYING$OTHER@X" -> {"MODE@ACTIVE:SURVEYING", "OTHER@X"}; none for "none".
  std::vector<std::string> modes() const;
  const std::map<std::string, std::string>& fields() const { return fields_; }

 private:
  std::map<std::string, std::string> fields_;
  std::vector<std::pair<std::string, std::string>> decision_;
};

// "speed,0,4,21:course,0,359,360" (IVPHELM_DOMAIN, or the summary's ivpdomain in quotes)
// -> "[speed,0,4,21] [course,0,359,360]".
std::string domainText(const std::string& domain);
