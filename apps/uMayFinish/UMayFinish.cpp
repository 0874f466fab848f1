#include "UMayFinish.h"

#include <ostream>

#include "MBUtils.h"
#include "WebOption.h"

UMayFinish::UMayFinish() {
  SetAppSynopsis(
      "uMayFinish connects to the MOOSDB and exits when finish_var has the value finish_val "
      "(exit code 0) or when DB_UPTIME exceeds max_db_uptime (exit code 1). Exit code 2: "
      "interrupted first; 3: could not run. In lock-step its exit stops the community's clock.");
  // The run is over when uMayFinish decides: a lock-step log then ends at the same instant on
  // every rerun (docs/lockstep.md).
  HaltClockOnQuit();
  Params()
      .add("finish_var", m_finish_var, "the variable that says the mission is done")
      .add("finish_val", m_finish_val, "the value of finish_var that ends the wait")
      .add("max_db_uptime", m_max_db_uptime,
           "DB_UPTIME (s) after which to give up; -1 = no limit; --max_time= overrides");
  Interface()
      .subscribes("<finish_var>", "MISSION_EVALUATED by default")
      .subscribes("DB_UPTIME", "only with a time limit");
}

void UMayFinish::PrintHelp(std::ostream& out) const {
  AppCastingMOOSApp::PrintHelp(out);
  out << "\nOptions of uMayFinish:\n"
      << "  --max_time=<secs>\n      Maximum DB_UPTIME before exiting (overrides max_db_uptime).\n";
  printWebOptionHelp(out);
  out << "\nExit codes:\n  0  finish_var reached finish_val\n  1  DB_UPTIME exceeded the limit\n"
      << "  2  interrupted before either\n  3  could not run\n";
}

bool UMayFinish::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  if (auto max_time = CommandLine().value("max_time")) {
    if (!setDoubleOnString(m_max_db_uptime, *max_time))
      reportConfigWarning("--max_time=" + *max_time + " is not a number; ignored");
  }
  m_finish_var = stripBlankEnds(m_finish_var);
  if (m_finish_var.empty() && m_max_db_uptime < 0)
    reportConfigWarning("neither finish_var nor max_db_uptime is set: this waits forever");
  registerVariables();
  return true;
}

bool UMayFinish::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  return true;
}

void UMayFinish::registerVariables() {
  if (!m_finish_var.empty()) Register(m_finish_var, 0);
  if (m_max_db_uptime >= 0) Register("DB_UPTIME", 0);
}

bool UMayFinish::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  for (const CMOOSMsg& msg : mail) {
    if (!m_finish_var.empty() && msg.GetKey() == m_finish_var)
      m_finish_var_value = msg.IsDouble() ? doubleToStringX(msg.GetDouble(), 6) : msg.GetString();
    else if (msg.GetKey() == "DB_UPTIME" && msg.IsDouble())
      m_db_uptime = msg.GetDouble();
  }
  decide();
  return true;
}

bool UMayFinish::finishValueSeen() const {
  if (!m_finish_var_value) return false;
  double a = 0, b = 0;
  if (setDoubleOnString(a, *m_finish_var_value) && setDoubleOnString(b, m_finish_val))
    return a == b;
  return MOOSStrCmp(stripBlankEnds(*m_finish_var_value), stripBlankEnds(m_finish_val));
}

void UMayFinish::decide() {
  if (m_exit_code) return;
  // Both may arrive in one batch; the mission having finished is the more useful answer.
  if (finishValueSeen())
    m_exit_code = kFinished;
  else if (m_max_db_uptime >= 0 && m_db_uptime && *m_db_uptime > m_max_db_uptime)
    m_exit_code = kTimedOut;
  else
    return;
  reportEvent(*m_exit_code == kFinished ? "Finish condition met" : "Max DB uptime exceeded");
}

bool UMayFinish::Iterate() {
  AppCastingMOOSApp::Iterate();
  if (m_exit_code) {
    // The final state is the last report the terminal and viewers see.
    AppCastingMOOSApp::PostReport("now");
    RequestQuit();
    return true;
  }
  AppCastingMOOSApp::PostReport();
  return true;
}

bool UMayFinish::buildReport() {
  m_msgs << "Config:\n"
         << "  Finish Var: " << m_finish_var << "\n"
         << "  Finish Val: " << m_finish_val << "\n"
         << "  Max DBTime: " << doubleToStringX(m_max_db_uptime, 2) << "\n\n"
         << "State:\n"
         << "  DB_UPTIME: "
         << (m_max_db_uptime < 0 ? "n/a"
             : m_db_uptime       ? doubleToString(*m_db_uptime, 1)
                                 : "")
         << "\n";
  if (!m_finish_var.empty())
    m_msgs << "  " << m_finish_var << ": " << m_finish_var_value.value_or("") << "\n";
  return true;
}
