// uXMS (users guide ch. 53): a terminal scope on the MOOSDB. The Scope model holds what is
// known and ScopeReport renders it; this class subscribes to what the model wants, feeds it
// mail and keys, and writes a report to stdout when the refresh mode says so, at most once
// per term_report_interval. The report is an appcast, so appcast viewers that ask for it get
// the same text (without colors) as APPCAST, whatever the refresh mode.
#pragma once

#include <memory>
#include <ostream>
#include <set>
#include <string>

#include "AppCastingMOOSApp.h"
#include "ConsoleInput.h"
#include "ConsoleKeys.h"
#include "ReportScreen.h"
#include "Scope.h"
#include "XMSCommandLine.h"

class XMS : public AppCastingMOOSApp {
 public:
  explicit XMS(XMSCommandLine command_line);

  void PrintHelp(std::ostream& out) const override;

 protected:
  bool OnStartUp() override;
  bool OnConnectToServer() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;
  bool Iterate() override;
  bool buildReport() override;

 private:
  void DeclareParams();
  void SyncSubscriptions();
  bool ReportDue() const;
  void WriteReport();

  XMSCommandLine cl_;
  ScopeSettings config_;  // as the mission file sets it; the command line is applied on top
  std::unique_ptr<Scope> scope_;
  std::unique_ptr<ConsoleKeys> keys_;
  std::unique_ptr<ConsoleInput> input_;

  std::set<std::string> reg_vars_;
  std::set<std::string> reg_sources_;
  bool reg_all_ = false;

  bool mail_changed_ = true;  // the first report comes without waiting for mail
  bool awaiting_current_values_ = false;
  bool key_redraw_ = false;  // a key changed something: redraw now, whatever the mode
  ReportScreen screen_;
  bool print_reports_ = true;      // false with TERM_REPORTING = false (appcasts only)
  bool colors_in_report_ = false;  // the terminal gets colors, the published appcast not
};
