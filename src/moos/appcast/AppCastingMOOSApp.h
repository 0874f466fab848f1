// A CMOOSApp that reports through appcasts (users guide ch. 91-92). Subclass it instead of
// CMOOSApp, implement buildReport() (write lines to m_msgs), and call the superclass from
// Iterate() (first AppCastingMOOSApp::Iterate(), last AppCastingMOOSApp::PostReport()),
// OnNewMail(), OnStartUp() and wherever variables are registered (RegisterVariables()).
//
// It answers APPCAST_REQ, posts APPCAST on demand, prints the same report on the terminal
// (unless TERM_REPORTING = false or stdout is not a terminal), at most once per
// term_report_interval real seconds, and posts <APP>_ITER_GAP and <APP>_ITER_LEN
// (<APP>_PID too for apps that ask for it with PostPidOnConnect()).
// Unknown or bad configuration lines become configuration warnings in the appcast.
#pragma once

#include <optional>
#include <sstream>
#include <string>

#include "AppCast.h"
#include "AppCastRequest.h"
#include "CMOOSApp.h"

class AppCastingMOOSApp : public CMOOSApp {
 public:
  AppCastingMOOSApp();

  bool Iterate() override;
  bool OnNewMail(MOOSMSG_LIST& mail) override;  // removes the APPCAST_REQ mail it handled
  bool OnStartUp() override;
  bool OnConnectToServer() override;  // registers the appcasting variables

  // Decides whether to build an appcast now and, if so, prints and/or publishes it.
  // Directive "now" forces one (still only published when requested); "noterm" skips the
  // terminal for this call.
  void PostReport(const std::string& directive = "");
  void RegisterVariables();

  // Fill m_msgs (cleared before each call). Returning false suppresses this appcast.
  virtual bool buildReport();

  void reportEvent(const std::string& text);
  void reportConfigWarning(const std::string& text);
  // For apps that parse their block by hand: warns about `param=value` unless the framework
  // itself handles that parameter (AppTick, CommsTick...).
  void reportUnhandledConfigWarning(const std::string& original_line);
  void reportRunWarning(const std::string& text);
  void retractRunWarning(const std::string& text);

  // Post <APP>_PID once per connection. The original's framework does not; some of its
  // apps do (pHelmIvP, pNodeReporter), and tools such as uMemWatch read it.
  void PostPidOnConnect();

  const AppCast& GetAppCast() const { return m_ac; }
  // Builds the appcast as PostReport does (buildReport() included); nothing if
  // buildReport() declined.
  std::optional<AppCast> MakeAppCast();
  bool GetTermReporting() const { return term_reporting_; }

 protected:
  void OnConfigWarning(const std::string& warning) override;

  std::stringstream m_msgs;
  unsigned int m_iteration = 0;
  double m_curr_time = 0;        // MOOS time at the start of this iteration
  double m_start_time = 0;       // MOOS time at start-up (event times are relative to it)
  std::string m_host_community;  // the global Community, else the DB's

 private:
  bool HandleAppCastRequest(const CMOOSMsg& msg);
  std::string IterVarPrefix() const;
  std::string NodeName() const;

  AppCast m_ac;
  AppCastRequests requests_;
  bool term_reporting_ = true;
  double term_report_interval_ = 0.6;  // real seconds
  double max_events_ = 8;
  double max_run_warnings_ = 10;
  double last_report_real_time_ = -1;
  double iterate_start_ = 0;
  double last_iterate_start_ = 0;
  // The first appcast is published unasked so viewers find the app; the original's logs
  // show exactly one such appcast per app (iteration 1).
  int startup_casts_ = 1;
  bool post_pid_ = false;
  bool pid_posted_ = false;
};
