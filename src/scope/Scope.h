// What uXMS knows (users guide ch. 53): the latest post of every variable it hears of, the
// history of its history variable, the processes on DB_CLIENTS, the MOOSDB's start time
// (times are shown relative to it) and the PROC_WATCH_SUMMARY. It also decides which
// variables and sources the app must subscribe to. No sockets, no terminal: mail goes in
// through onMail(), the report comes out of ScopeReport.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "HistoryLog.h"
#include "MOOSMsg.h"
#include "ProcessTable.h"
#include "ScopeSettings.h"

class Scope {
 public:
  // Variables uXMS always subscribes to for itself (53.10.2).
  static const std::vector<std::string>& ownVariables();

  explicit Scope(ScopeSettings settings = {});

  ScopeSettings& settings() { return settings_; }
  const ScopeSettings& settings() const { return settings_; }

  // One message from the DB, handled at MOOS time `now`. True if it changes what the
  // current content mode shows (the events refresh mode writes a report then).
  bool onMail(const CMOOSMsg& msg, double now);

  // The subscriptions the app should hold now.
  std::set<std::string> wantedVariables() const;
  std::set<std::string> wantedSources() const;
  bool wantsAllVariables() const { return settings_.display_all; }

  // Run-time changes from the console (53.3.3, 53.6).
  void includeProcess(const std::string& name);
  void excludeProcess(const std::string& name);
  // 'a': back to the variables shown at start-up (display_all and sources as configured,
  // no included or excluded processes).
  void revertToStartup();

  // The variables the scoping report lists, in name order, after the filter, the masks and
  // the excluded processes.
  std::vector<std::string> scopingRows() const;
  // The latest post of `var`; nothing if it was never written (a virgin variable).
  const CMOOSMsg* latest(const std::string& var) const;
  // MOOS time of the DB's start, from DB_UPTIME; until that arrives, uXMS's own start.
  double dbStartTime() const { return db_start_; }
  // The origin to use until DB_UPTIME tells the real one.
  void setFallbackStartTime(double t) {
    if (!db_start_known_) db_start_ = t;
  }
  const HistoryLog& history() const { return history_; }
  const ProcessTable& processes() const { return procs_; }
  const std::optional<std::string>& procWatchSummary() const { return proc_watch_summary_; }

 private:
  bool scoped(const std::string& var) const;
  bool fromWantedSource(const std::string& source) const;

  ScopeSettings settings_;
  std::vector<std::string> startup_sources_;
  bool startup_all_ = false;
  std::map<std::string, CMOOSMsg> latest_;
  std::map<std::string, std::string> discovered_;  // variable -> the source that led to it
  HistoryLog history_;
  ProcessTable procs_;
  std::optional<std::string> proc_watch_summary_;
  double db_start_ = 0;
  bool db_start_known_ = false;
};
