#include "AppCastingMOOSApp.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "MBUtils.h"

AppCastingMOOSApp::AppCastingMOOSApp() {
  BaseParams()
      .add("term_report_interval", term_report_interval_, 0, 30,
           "least real seconds between two appcasts / terminal reports")
      .add("max_appcast_events", max_events_, 1, 100, "events kept in the appcast")
      .add("max_appcast_run_warnings", max_run_warnings_, 1, 100,
           "distinct run warnings kept in the appcast")
      .add("app_logging", "string", "false",
           "accepted for compatibility with mission files; app logging is not provided",
           [](const std::string&, std::string&) { return true; });
  Interface()
      .subscribes("APPCAST_REQ", "requests for appcasts (node, app, duration, key, thresh)")
      .publishes("APPCAST", "this app's appcast, when requested")
      .publishes("<APP>_ITER_GAP", "time between iterations / scheduled interval")
      .publishes("<APP>_ITER_LEN", "time spent in an iteration / scheduled interval")
      .publishes("<APP>_STATUS", "app status every 2 s");
}

void AppCastingMOOSApp::PostPidOnConnect() {
  post_pid_ = true;
  Interface().publishes("<APP>_PID", "process id, once per connection");
}

void AppCastingMOOSApp::OnConfigWarning(const std::string& warning) {
  reportConfigWarning(warning);
}

std::string AppCastingMOOSApp::IterVarPrefix() const { return toupper(GetAppName()); }

std::string AppCastingMOOSApp::NodeName() const {
  return m_host_community.empty() ? GetCommunityName() : m_host_community;
}

bool AppCastingMOOSApp::OnStartUp() {
  m_start_time = GetAppStartTime();
  m_curr_time = MOOSTime();
  m_MissionReader.GetValue("Community", m_host_community);

  // TERM_REPORTING = false says no terminal; true insists on one even when stdout is not a
  // terminal; without it the isatty() test decides (guide ch. 92.4).
  term_reporting_ = isatty(STDOUT_FILENO) != 0;
  std::string term;
  if (m_MissionReader.GetValue("TERM_REPORTING", term)) {
    if (MOOSStrCmp(term, "true"))
      term_reporting_ = true;
    else if (MOOSStrCmp(term, "false"))
      term_reporting_ = false;
    else
      reportConfigWarning("TERM_REPORTING must be true or false, not '" + term + "'");
  }
  if (auto v = CommandLine().value("termint")) {
    double d = 0;
    if (setDoubleOnString(d, *v) && d >= 0 && d <= 30)
      term_report_interval_ = d;
    else
      reportConfigWarning("--termint must be a number in [0,30], not '" + *v + "'");
  }
  // The name the DB knows the app by (they differ under --moos_name=, e.g. uXMS_871).
  m_ac.setProcName(GetMOOSName());
  m_ac.setNodeName(NodeName());
  m_ac.setMaxEvents(static_cast<size_t>(max_events_));
  m_ac.setMaxRunWarnings(static_cast<size_t>(max_run_warnings_));
  return true;
}

bool AppCastingMOOSApp::OnConnectToServer() {
  RegisterVariables();
  return true;
}

void AppCastingMOOSApp::RegisterVariables() {
  Register("APPCAST_REQ", 0);
  pid_posted_ = false;  // a fresh connection (maybe a fresh DB) gets the pid again
}

bool AppCastingMOOSApp::Iterate() {
  ++m_iteration;
  m_curr_time = MOOSTime();
  iterate_start_ = m_curr_time;
  if (IsConnected()) {
    double freq = GetAppFreq();
    if (freq > 0 && last_iterate_start_ > 0)
      Notify(IterVarPrefix() + "_ITER_GAP", (iterate_start_ - last_iterate_start_) * freq);
    if (post_pid_ && !pid_posted_) pid_posted_ = Notify(IterVarPrefix() + "_PID", double(getpid()));
  }
  last_iterate_start_ = iterate_start_;
  return true;
}

bool AppCastingMOOSApp::OnNewMail(MOOSMSG_LIST& mail) {
  for (auto it = mail.begin(); it != mail.end();) {
    if (it->GetKey() == "APPCAST_REQ") {
      HandleAppCastRequest(*it);
      it = mail.erase(it);
    } else {
      ++it;
    }
  }
  return true;
}

bool AppCastingMOOSApp::HandleAppCastRequest(const CMOOSMsg& msg) {
  auto request = AppCastRequest::parse(msg.GetString());
  if (!request || !request->matches(NodeName(), GetAppName())) return false;
  requests_.add(*request, MOOSPacingTime());
  return true;
}

bool AppCastingMOOSApp::buildReport() { return true; }

std::optional<AppCast> AppCastingMOOSApp::MakeAppCast() {
  m_msgs.str("");
  m_msgs.clear();
  if (!buildReport()) return std::nullopt;
  m_ac.setIteration(m_iteration);
  m_ac.setNodeName(NodeName());
  m_ac.setMessages(m_msgs.str());
  return m_ac;
}

// generate = (terminal || requested) && !recent;  publish = generate && requested, where
// requested = an unexpired request whose threshold is met (guide ch. 92.7).
void AppCastingMOOSApp::PostReport(const std::string& directive) {
  double freq = GetAppFreq();
  if (freq > 0 && IsConnected())
    Notify(IterVarPrefix() + "_ITER_LEN", (MOOSTime() - iterate_start_) * freq);

  double now = MOOSPacingTime();  // real seconds, or the lock-step clock
  unsigned run_warnings = m_ac.getRunWarningCount();
  bool requested = startup_casts_ > 0 || requests_.requested(now, run_warnings);
  bool terminal = term_reporting_ && directive != "noterm";
  bool recent = directive != "now" && last_report_real_time_ >= 0 &&
                now - last_report_real_time_ < term_report_interval_;
  if (!(terminal || requested) || recent) return;

  std::optional<AppCast> cast = MakeAppCast();
  if (!cast) return;
  last_report_real_time_ = now;
  if (terminal) std::cout << "\n\n" << cast->getFormattedString() << std::flush;
  if (requested && IsConnected() && Notify("APPCAST", cast->serialize())) {
    requests_.published(run_warnings);
    if (startup_casts_ > 0) --startup_casts_;
  }
}

void AppCastingMOOSApp::reportEvent(const std::string& text) {
  double start = GetAppStartTime();
  m_ac.addEvent(text, start > 0 ? MOOSTime() - start : 0);
}

void AppCastingMOOSApp::reportConfigWarning(const std::string& text) {
  m_ac.addConfigWarning(text);
}

void AppCastingMOOSApp::reportUnhandledConfigWarning(const std::string& original_line) {
  std::string rest = original_line;
  std::string param = biteStringX(rest, '=');
  if (BaseParams().find(param)) return;
  reportConfigWarning("Unhandled config line: " + original_line);
}

void AppCastingMOOSApp::reportRunWarning(const std::string& text) { m_ac.addRunWarning(text); }

void AppCastingMOOSApp::retractRunWarning(const std::string& text) { m_ac.retractRunWarning(text); }
