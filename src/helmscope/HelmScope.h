// uHelmScope's model (users guide ch. 47): what it knows of the helm and the variables it
// scopes, its display switches and refresh mode, and what each key does. Free of sockets and
// terminals: the app feeds it mail and keys, and draws helmScopeReport() when it asks.
//
// The helm's posts it reads: IVPHELM_SUMMARY (journal style, HelmSummaryState),
// IVPHELM_STATE, IVPHELM_DOMAIN, IVPHELM_MODESET, IVPHELM_STATEVARS (whose variables join
// the scope list), IVPHELM_LIFE_EVENT and BHV_WARNING. Behavior posts are the helm's posts
// whose source-aux is "<iteration>:<behavior>": the latest of each behavior and variable.
#pragma once

#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "HelmSummaryState.h"
#include "MOOSMsg.h"

enum class HelmScopeRefresh { Paused, Streaming, Unthrottled };
enum class HelmScopeContent { Normal, Warnings, LifeEvents, Modes, Help };

struct HelmScopeSettings {
  bool paused = true;  // the guide: "Default value is true"
  bool display_moos_scope = true;
  bool display_bhv_posts = true;
  bool display_virgins = true;
  bool truncated_output = false;
  bool behaviors_concise = true;
};

class HelmScope {
 public:
  static constexpr size_t kMaxHistory = 200;  // warnings and life events kept

  struct ScopeEntry {
    std::string source, community, value;  // value as shown (strings quoted)
    double time = -1;                      // < 0: virgin
  };
  struct BehaviorPost {
    std::string value;
    long iteration = 0;
  };

  explicit HelmScope(HelmScopeSettings settings = {});

  // Variables to scope on (a comma-separated list); duplicates are ignored.
  void addScopeVars(const std::string& list);
  const std::vector<std::string>& scopeVars() const { return scope_order_; }
  // Variables the app should register for: the helm's, and the scope list.
  std::vector<std::string> subscriptions() const;

  // One piece of mail; `start_time` makes the scope's times relative. True when it changes
  // what the report shows.
  bool handleMail(const CMOOSMsg& msg, double start_time);
  // A typed key; true when the screen should be redrawn now.
  bool onKey(char key);
  // Streaming: a new summary came since the last report. Paused: a report was asked for
  // (space) and not yet drawn.
  bool reportDue() const;
  void reportDrawn();

  HelmScopeSettings& settings() { return settings_; }
  const HelmScopeSettings& settings() const { return settings_; }
  HelmScopeRefresh refresh() const { return refresh_; }
  HelmScopeContent content() const { return content_; }

  const HelmSummaryState& summary() const { return summary_; }
  const std::string& helmState() const { return helm_state_; }
  const std::string& domain() const { return domain_; }
  const std::string& modeSet() const { return modeset_; }
  const std::map<std::string, ScopeEntry>& scope() const { return scope_; }
  // (behavior, variable) -> its latest post.
  const std::map<std::pair<std::string, std::string>, BehaviorPost>& behaviorPosts() const {
    return posts_;
  }
  const std::deque<std::pair<double, std::string>>& warnings() const { return warnings_; }
  const std::deque<std::string>& lifeEvents() const { return life_; }
  // The largest solve/create/loop time seen (the report's "(max=...)").
  double maxSeen(const std::string& key) const;
  unsigned reportsWritten() const { return reports_; }

 private:
  HelmScopeSettings settings_;
  HelmScopeRefresh refresh_ = HelmScopeRefresh::Streaming;
  HelmScopeContent content_ = HelmScopeContent::Normal;
  HelmSummaryState summary_;
  std::string helm_state_, domain_, modeset_;
  std::vector<std::string> scope_order_;
  std::map<std::string, ScopeEntry> scope_;
  std::map<std::pair<std::string, std::string>, BehaviorPost> posts_;
  std::deque<std::pair<double, std::string>> warnings_;
  std::deque<std::string> life_;
  std::map<std::string, double> max_seen_;
  bool new_summary_ = true;
  bool single_update_ = false;
  unsigned reports_ = 0;
};

// "3:waypt_survey" -> (3, "waypt_survey"); nothing for other source-aux texts.
std::optional<std::pair<long, std::string>> behaviorOfSourceAux(const std::string& aux);
