// uMayFinish (guide ch. 69): connects to a MOOSDB and exits once `finish_var` has the value
// `finish_val` (exit code 0) or DB_UPTIME exceeds `max_db_uptime` / --max_time (exit code 1),
// so a launch script can wait for a headless mission and then bring it down.
#pragma once

#include <optional>
#include <string>

#include "AppCastingMOOSApp.h"

class UMayFinish : public AppCastingMOOSApp {
 public:
  static constexpr int kFinished = 0;
  static constexpr int kTimedOut = 1;
  // Ours (the guide documents 0 and 1 only): signalled before either happened, or could not
  // start (no mission file, no usable port).
  static constexpr int kInterrupted = 2;
  static constexpr int kCouldNotRun = 3;

  UMayFinish();

  // Set once the app has decided to exit.
  std::optional<int> exitCode() const { return m_exit_code; }
  double maxDBUptime() const { return m_max_db_uptime; }

  void PrintHelp(std::ostream& out) const override;

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void registerVariables();
  bool finishValueSeen() const;
  void decide();

  std::string m_finish_var = "MISSION_EVALUATED";
  std::string m_finish_val = "true";
  double m_max_db_uptime = -1;  // < 0: no time limit

  std::optional<std::string> m_finish_var_value;
  std::optional<double> m_db_uptime;
  std::optional<int> m_exit_code;
};
