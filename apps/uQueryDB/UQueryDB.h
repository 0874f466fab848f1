// uQueryDB (named in the users guide, 22.1; the original's mission scripts poll a running
// mission with it): connects to a MOOSDB, waits until its pass conditions hold (exit code 0)
// or a fail condition holds, or max_time passes (exit code 1). docs/uquerydb.md.
#pragma once

#include <optional>
#include <string>

#include "AppCastingMOOSApp.h"
#include "DBQuery.h"

class UQueryDB : public AppCastingMOOSApp {
 public:
  static constexpr int kPass = 0;
  static constexpr int kFail = 1;
  static constexpr int kInterrupted = 2;  // signalled before an answer
  static constexpr int kCouldNotRun = 3;  // bad condition, no mission file or port

  UQueryDB();
  std::optional<int> exitCode() const { return m_exit; }
  void PrintHelp(std::ostream& out) const override;

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void addCondition(const std::string& text, bool pass);
  void decide(int code);

  DBQuery m_query;
  double m_max_time = -1;  // MOOS seconds; < 0: wait as long as it takes
  bool m_bad_config = false;
  bool m_snapshot = false;  // the values the DB held when we registered are in
  std::optional<int> m_exit;
};
