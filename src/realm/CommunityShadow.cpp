#include "CommunityShadow.h"

#include "DBRWSummary.h"

namespace {
// Wildcard subscriptions name no one variable to shadow.
bool isPattern(const std::string& var) { return var.find_first_of("*?") != std::string::npos; }
}  // namespace

CommunityShadow::CommunityShadow(std::string community) : community_(std::move(community)) {}

CommunityShadow::Change CommunityShadow::applyRWSummary(const std::string& summary) {
  Change change;
  std::map<std::string, AppVars> apps;
  for (const AppReadWrite& entry : parseDBRWSummary(summary)) {
    AppVars& vars = apps[entry.app];
    for (const std::string& v : entry.subscribes)
      if (!v.empty() && !isPattern(v)) vars.subs.insert(v);
    for (const std::string& v : entry.publishes)
      if (!v.empty() && !isPattern(v)) vars.pubs.insert(v);
    if (!apps_.count(entry.app)) change.new_apps.push_back(entry.app);
    for (const auto* set : {&vars.subs, &vars.pubs})
      for (const std::string& v : *set)
        if (known_vars_.insert(v).second) change.new_vars.push_back(v);
  }
  apps_ = std::move(apps);
  return change;
}

void CommunityShadow::onMail(const CMOOSMsg& msg) { latest_[msg.GetKey()] = msg; }

std::vector<std::string> CommunityShadow::knownApps() const {
  std::set<std::string> names = {dbName()};
  for (const auto& [app, vars] : apps_) names.insert(app);
  return {names.begin(), names.end()};
}

std::set<std::string> CommunityShadow::subscriptions(const std::string& app) const {
  auto it = apps_.find(app);
  return it == apps_.end() ? std::set<std::string>{} : it->second.subs;
}

std::set<std::string> CommunityShadow::publications(const std::string& app) const {
  if (app == dbName()) {
    std::set<std::string> out;
    for (const auto& [var, msg] : latest_)
      if (msg.GetSource() == app) out.insert(var);
    return out;
  }
  auto it = apps_.find(app);
  return it == apps_.end() ? std::set<std::string>{} : it->second.pubs;
}

size_t CommunityShadow::subscribedVarCount() const {
  std::set<std::string> all;
  for (const auto& [app, vars] : apps_) all.insert(vars.subs.begin(), vars.subs.end());
  return all.size();
}

size_t CommunityShadow::publishedVarCount() const {
  std::set<std::string> all;
  for (const auto& [app, vars] : apps_) all.insert(vars.pubs.begin(), vars.pubs.end());
  return all.size();
}

size_t CommunityShadow::uniqueVarCount() const {
  std::set<std::string> all;
  for (const auto& [app, vars] : apps_) {
    all.insert(vars.subs.begin(), vars.subs.end());
    all.insert(vars.pubs.begin(), vars.pubs.end());
  }
  return all.size();
}

const CMOOSMsg* CommunityShadow::latest(const std::string& var) const {
  auto it = latest_.find(var);
  return it == latest_.end() ? nullptr : &it->second;
}
