#include "HelmScope.h"

#include <algorithm>

#include "MBUtils.h"
#include "ValueText.h"

namespace {

const std::vector<std::string>& helmVariables() {
  static const std::vector<std::string> v = {
      "IVPHELM_SUMMARY",   "IVPHELM_STATE",      "IVPHELM_DOMAIN", "IVPHELM_MODESET",
      "IVPHELM_STATEVARS", "IVPHELM_LIFE_EVENT", "BHV_WARNING"};
  return v;
}

}  // namespace

std::optional<std::pair<long, std::string>> behaviorOfSourceAux(const std::string& aux) {
  const size_t colon = aux.find(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 >= aux.size()) return std::nullopt;
  const std::string head = aux.substr(0, colon);
  if (head.size() > 9 ||
      !std::all_of(head.begin(), head.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  return std::make_pair(std::stol(head), aux.substr(colon + 1));
}

HelmScope::HelmScope(HelmScopeSettings settings) : settings_(settings) {
  refresh_ = settings_.paused ? HelmScopeRefresh::Paused : HelmScopeRefresh::Streaming;
}

void HelmScope::addScopeVars(const std::string& list) {
  for (const std::string& raw : parseString(list, ',')) {
    const std::string var = stripBlankEnds(raw);
    if (var.empty() || scope_.count(var)) continue;
    scope_order_.push_back(var);
    scope_[var] = ScopeEntry{};
  }
}

std::vector<std::string> HelmScope::subscriptions() const {
  std::vector<std::string> v = helmVariables();
  for (const std::string& s : scope_order_)
    if (std::find(v.begin(), v.end(), s) == v.end()) v.push_back(s);
  return v;
}

bool HelmScope::handleMail(const CMOOSMsg& msg, double start_time) {
  const std::string& key = msg.GetKey();
  bool changed = false;
  if (auto it = scope_.find(key); it != scope_.end()) {
    it->second.source = msg.GetSource();
    it->second.community = msg.GetCommunity();
    it->second.time = msg.GetTime() - start_time;
    it->second.value = valueText(msg);
    changed = true;
  }
  if (auto bhv = behaviorOfSourceAux(msg.GetSourceAux())) {
    posts_[{bhv->second, key}] = {msg.IsDouble() ? doubleText(msg.GetDouble()) : msg.GetString(),
                                  bhv->first};
    changed = true;
  }
  if (!msg.IsString()) return changed;
  const std::string& value = msg.GetString();
  if (key == "IVPHELM_SUMMARY") {
    summary_.apply(value);
    for (const char* k : {"solve_time", "create_time", "loop_time"}) {
      double& m = max_seen_[k];
      m = std::max({m, summary_.number(k), summary_.number(std::string("max_") + k)});
    }
    new_summary_ = true;
    return true;
  }
  if (key == "IVPHELM_STATE") {
    changed = changed || helm_state_ != value;
    helm_state_ = value;
  } else if (key == "IVPHELM_DOMAIN") {
    domain_ = value;
  } else if (key == "IVPHELM_MODESET") {
    modeset_ = value;
  } else if (key == "IVPHELM_STATEVARS") {
    addScopeVars(value);  // the app registers for the new ones
    changed = true;
  } else if (key == "IVPHELM_LIFE_EVENT") {
    life_.push_back(value);
    if (life_.size() > kMaxHistory) life_.pop_front();
  } else if (key == "BHV_WARNING") {
    warnings_.emplace_back(msg.GetTime() - start_time, value);
    if (warnings_.size() > kMaxHistory) warnings_.pop_front();
  }
  return changed;
}

bool HelmScope::onKey(char key) {
  switch (key) {
    case 'h':
    case 'H':
      content_ = HelmScopeContent::Help;
      refresh_ = HelmScopeRefresh::Paused;
      return true;
    case ' ':
      refresh_ = HelmScopeRefresh::Paused;
      if (content_ == HelmScopeContent::Help) content_ = HelmScopeContent::Normal;
      single_update_ = true;
      return true;
    case 'r':
      refresh_ = HelmScopeRefresh::Streaming;
      if (content_ == HelmScopeContent::Help) content_ = HelmScopeContent::Normal;
      return true;
    case 'R':
      refresh_ = HelmScopeRefresh::Unthrottled;
      if (content_ == HelmScopeContent::Help) content_ = HelmScopeContent::Normal;
      return true;
    case 'd':
    case 'D':
      content_ = HelmScopeContent::Normal;
      return true;
    case 'w':
    case 'W':
      content_ = HelmScopeContent::Warnings;
      return true;
    case 'l':
    case 'L':
      content_ = HelmScopeContent::LifeEvents;
      return true;
    case 'm':
    case 'M':
      content_ = HelmScopeContent::Modes;
      return true;
    case 'b':
    case 'B':
      settings_.behaviors_concise = !settings_.behaviors_concise;
      return true;
    case '\'':
    case 't':
    case 'T':
      settings_.truncated_output = !settings_.truncated_output;
      return true;
    case 'v':
    case 'V':
    case 'g':
    case 'G':
      settings_.display_virgins = !settings_.display_virgins;
      return true;
    case '#':
      settings_.display_moos_scope = !settings_.display_moos_scope;
      return true;
    case '@':
    case 'o':
    case 'O':
      settings_.display_bhv_posts = !settings_.display_bhv_posts;
      return true;
    default:
      return false;
  }
}

bool HelmScope::reportDue() const {
  if (refresh_ == HelmScopeRefresh::Paused) return single_update_;
  return new_summary_;
}

void HelmScope::reportDrawn() {
  ++reports_;
  new_summary_ = false;
  single_update_ = false;
}

double HelmScope::maxSeen(const std::string& key) const {
  auto it = max_seen_.find(key);
  return it == max_seen_.end() ? 0 : it->second;
}
