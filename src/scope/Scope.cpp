#include "Scope.h"

#include <algorithm>

#include "MBUtils.h"

const std::vector<std::string>& Scope::ownVariables() {
  static const std::vector<std::string> vars = {"DB_UPTIME", "DB_CLIENTS", "PROC_WATCH_SUMMARY"};
  return vars;
}

Scope::Scope(ScopeSettings settings)
    : settings_(std::move(settings)),
      startup_sources_(settings_.sources),
      startup_all_(settings_.display_all),
      history_(ScopeSettings::kMaxHistory) {}

bool Scope::fromWantedSource(const std::string& source) const {
  // Runs for every message, so it looks the name up instead of building wantedSources().
  if (std::find(settings_.sources.begin(), settings_.sources.end(), source) !=
      settings_.sources.end())
    return true;
  for (const ProcessTable::Process& p : procs_.processes())
    if (p.name == source) return p.mark == ProcessTable::Mark::Included;
  return false;
}

bool Scope::scoped(const std::string& var) const {
  if (settings_.display_all) return true;
  if (var == settings_.history_var) return true;
  if (discovered_.count(var)) return true;
  return std::find(settings_.vars.begin(), settings_.vars.end(), var) != settings_.vars.end();
}

bool Scope::onMail(const CMOOSMsg& msg, double now) {
  const std::string& var = msg.GetKey();
  if (var == "DB_UPTIME" && msg.IsDouble()) {
    db_start_ = msg.GetTime() - msg.GetDouble();
    db_start_known_ = true;
  } else if (var == "DB_CLIENTS" && msg.IsString()) {
    procs_.onClients(msg.GetString(), now);
  } else if (var == "PROC_WATCH_SUMMARY" && msg.IsString()) {
    proc_watch_summary_ = msg.GetString();
  }
  procs_.onMail(msg.GetSource(), now);
  // A variable written by a scoped source joins the scope list, and stays on it whoever
  // writes it next (53.4.7: not a filter on the source).
  if (!discovered_.count(var) && fromWantedSource(msg.GetSource()))
    discovered_[var] = msg.GetSource();
  latest_[var] = msg;
  if (!settings_.history_var.empty() && var == settings_.history_var) history_.add(msg);

  switch (settings_.content_mode) {
    case ContentMode::Scoping:
      return scoped(var);
    case ContentMode::History:
      return var == settings_.history_var;
    case ContentMode::Procs:
      return var == "DB_CLIENTS" || var == "PROC_WATCH_SUMMARY";
    case ContentMode::Help:
      break;
  }
  return false;
}

std::set<std::string> Scope::wantedVariables() const {
  std::set<std::string> vars(ownVariables().begin(), ownVariables().end());
  vars.insert(settings_.vars.begin(), settings_.vars.end());
  if (!settings_.history_var.empty()) vars.insert(settings_.history_var);
  for (const auto& [var, source] : discovered_) vars.insert(var);
  return vars;
}

std::set<std::string> Scope::wantedSources() const {
  std::set<std::string> sources(settings_.sources.begin(), settings_.sources.end());
  for (const std::string& p : procs_.included()) sources.insert(p);
  return sources;
}

void Scope::includeProcess(const std::string& name) {
  procs_.setMark(name, ProcessTable::Mark::Included);
  // Variables it already wrote join at once; later ones join as their mail arrives.
  for (const auto& [var, msg] : latest_)
    if (msg.GetSource() == name && !discovered_.count(var)) discovered_[var] = name;
}

void Scope::excludeProcess(const std::string& name) {
  procs_.setMark(name, ProcessTable::Mark::Excluded);
}

void Scope::revertToStartup() {
  settings_.display_all = startup_all_;
  settings_.sources = startup_sources_;
  procs_.clearMarks();
  std::erase_if(discovered_, [this](const auto& entry) {
    return std::find(startup_sources_.begin(), startup_sources_.end(), entry.second) ==
           startup_sources_.end();
  });
}

const CMOOSMsg* Scope::latest(const std::string& var) const {
  auto it = latest_.find(var);
  return it == latest_.end() ? nullptr : &it->second;
}

std::vector<std::string> Scope::scopingRows() const {
  std::set<std::string> names;
  if (settings_.display_all)
    for (const auto& [var, msg] : latest_) names.insert(var);
  for (const std::string& v : settings_.vars) names.insert(v);
  if (!settings_.history_var.empty()) names.insert(settings_.history_var);
  for (const auto& [var, source] : discovered_) names.insert(var);

  std::vector<std::string> rows;
  for (const std::string& var : names) {
    if (!settings_.filter.empty() && !strContains(var, settings_.filter)) continue;
    const CMOOSMsg* msg = latest(var);
    if (!msg) {
      if (settings_.display_virgins) rows.push_back(var);
      continue;
    }
    if (!settings_.display_empty_strings && msg->IsString() && msg->GetString().empty()) continue;
    if (procs_.isExcluded(msg->GetSource())) continue;
    rows.push_back(var);
  }
  return rows;
}
