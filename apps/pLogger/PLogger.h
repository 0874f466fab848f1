// pLogger (essentials.md §4): records what the community publishes in the session folder's
// .alog, .xlog, .ylog, .blog and .slog files. The files themselves are LogSession's job
// (src/logger); this class chooses what to subscribe to, routes each message to its file,
// answers PLOGGER_CMD and LOGGER_RESTART, and makes sure that on SIGINT/SIGTERM every
// message the DB handed over reaches the files before the process exits.
#pragma once

#include <atomic>
#include <ctime>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "CMOOSApp.h"
#include "LogRequest.h"
#include "LogSession.h"
#include "WildcardSelector.h"

class PLogger : public CMOOSApp {
 public:
  PLogger();
  // Thread-safe (called from the signal thread): write out all mail, close the files and
  // quit. A second call quits at once.
  void RequestShutdown();

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnDisconnectFromServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  void OnQuit() override;

 private:
  struct Logged {
    LogRequest request;
    double last_heard = 0;  // MOOS time, for MONITOR
    bool reported_missing = false;
  };
  void declareParams();
  void declareInterface();
  // Adds a Log request; false if the variable is already logged.
  bool addLogRequest(const LogRequest& request);
  LogSessionOptions sessionOptions() const;
  bool startSession(std::string& error);
  void handleMessage(const CMOOSMsg& msg, double now);
  void handleCommand(const CMOOSMsg& msg);
  void restartSession();
  // Hands all waiting mail to OnNewMail(); false if there was none.
  bool takeWaitingMail();
  void drainAndQuit();
  void checkWriter();
  void checkMonitors(double now);
  // Problems found while running: stderr (once per text), MOOS_DEBUG and the _STATUS error.
  void runWarning(const std::string& text);
  void retractRunWarning();

  // Configuration (names as in the original's block; defaults as documented).
  std::vector<std::string> log_order_;  // logged variables, in Log order
  std::unordered_map<std::string, Logged> logged_;
  WildcardSelector wildcards_;
  bool wildcard_logging_ = false;
  bool exclusion_log_ = false;
  bool async_log_ = true;
  bool sync_log_ = false;
  double sync_period_ = 1.0;
  std::string file_ = "MOOSLog";
  std::string path_ = "./";
  bool path_given_ = false;
  bool time_stamp_ = true;
  bool utc_directories_ = false;
  std::string summary_file_ = "./.LastOpenedMOOSLogDirectory";
  int double_precision_ = 5;
  bool log_aux_src_ = false;
  bool mark_externals_ = false;
  bool mark_data_type_ = false;
  bool compress_alogs_ = false;
  int dynamic_sync_columns_ = 0;

  // Run state.
  LogSession session_;
  std::string parent_;     // PATH or GlobalLogPath, resolved at start-up
  std::string cmd_var_;    // <APPNAME>_CMD
  std::string community_;  // the global Community until the DB names its own
  double log_start_ = 0;
  std::time_t session_wall_clock_ = 0;  // names the current session's folder
  double last_directory_post_ = 0;
  bool restart_requested_ = false;
  std::atomic<int> shutdown_requests_{0};
  std::atomic<bool> drain_on_quit_{false};
  std::string run_warning_;
};
