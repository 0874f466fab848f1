// uProcessWatch (users guide ch. 50): follows DB_CLIENTS for the watched processes (the
// logic is ProcessWatch in src/procwatch) and posts PROC_WATCH_EVENT, PROC_WATCH_SUMMARY,
// PROC_WATCH_FULL_SUMMARY, PROC_WATCH_TIME_WARP and the per-process presence variables,
// each under its post_mapping name; missing processes are appcast run warnings.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "AppCastingMOOSApp.h"
#include "ProcessWatch.h"

class UProcessWatch : public AppCastingMOOSApp {
 public:
  UProcessWatch();

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void registerVariables();
  std::vector<std::string> readAntlerList();
  void handleClients(const std::string& db_clients);
  void handleExcuse(const CMOOSMsg& msg);
  void handleStatus(const CMOOSMsg& msg);
  void updateWarnings();
  void postSummaries();
  std::string mapped(const std::string& var) const;  // its post_mapping name
  void post(const std::string& var, const std::string& value);

  // Configuration
  WatchAll m_watch_all = WatchAll::All;
  std::vector<WatchPattern> m_watch_patterns;
  std::vector<WatchPattern> m_nowatch_patterns;
  bool m_allow_retractions = true;
  double m_summary_wait = -1;
  std::map<std::string, std::string> m_post_mapping;

  ProcessWatch m_watch;
  std::map<std::string, bool> m_warned;         // proc -> run warning standing
  std::map<std::string, std::string> m_posted;  // var -> last value posted
  double m_summary_time = -1;                   // MOOS time of the last summary post
};
