#include "PDeadManPost.h"

#include <iomanip>

#include "MBUtils.h"

PDeadManPost::PDeadManPost() {
  SetAppSynopsis(
      "pDeadManPost posts its deadflags when no mail has arrived on the heartbeat variable for "
      "max_noheart seconds: once, on every iteration until the next heartbeat (repeat), or "
      "once per silence of max_noheart (reset).");
  auto active = [this](const std::string& v, std::string& why) {
    if (setBooleanOnString(m_active_at_start, v)) return true;
    return why = "expected true or false", false;
  };
  Params()
      .add("heartbeat_var", m_heartbeat_var, "the variable whose mail is the heartbeat")
      .add("active_at_start", "bool", "true",
           "the timer runs from start-up; false: from the first heartbeat", active)
      .add(
          "deadflag", "VAR=value", "none", "posted when the heartbeat stops",
          [this](const std::string& v, std::string& why) {
            auto flag = MissionFlag::parse(v);
            if (!flag) return why = "expected VAR=value", false;
            m_deadflags.push_back(*flag);
            return true;
          },
          true)
      .add("max_noheart", "double > 0", "10", "seconds without a heartbeat before the deadflags",
           [this](const std::string& v, std::string& why) {
             if (setPosDoubleOnString(m_max_noheart, v)) return true;
             return why = "expected a number > 0", false;
           })
      .add("post_policy", "once|repeat|reset", "once",
           "post once; on each iteration until a heartbeat; or once per timeout",
           [this](const std::string& v, std::string& why) {
             auto p = parsePostPolicy(v);
             if (!p) return why = "expected once, repeat or reset", false;
             m_policy = *p;
             return true;
           })
      .add("active_on_start", "bool", "true", "the same as active_at_start (guide 59.4's name)",
           active);
  Interface()
      .subscribes("<heartbeat_var>", "any mail is a heartbeat")
      .publishes("<deadflag variables>", "the deadflags, when the heartbeat stops");
}

bool PDeadManPost::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  if (m_heartbeat_var.empty()) reportConfigWarning("no heartbeat_var: no heartbeat can come");
  if (m_deadflags.empty()) reportConfigWarning("no deadflag: nothing to post");
  m_timer.configure(m_max_noheart, m_active_at_start, m_policy);
  m_timer.start(MOOSTime());
  registerVariables();
  return true;
}

bool PDeadManPost::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  return true;
}

void PDeadManPost::registerVariables() {
  if (!m_heartbeat_var.empty()) Register(m_heartbeat_var, 0);
}

bool PDeadManPost::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  for (const CMOOSMsg& msg : mail)
    if (msg.GetKey() == m_heartbeat_var) m_timer.heartbeat(MOOSTime());
  return true;
}

bool PDeadManPost::Iterate() {
  AppCastingMOOSApp::Iterate();
  if (m_timer.check(m_curr_time)) postDeadFlags();
  AppCastingMOOSApp::PostReport();
  return true;
}

void PDeadManPost::postDeadFlags() {
  for (const MissionFlag& f : m_deadflags) {
    if (auto number = f.numberValue(f.value))
      Notify(f.var, *number);
    else
      Notify(f.var, f.value);
  }
  reportEvent("No heartbeat on " + m_heartbeat_var + " for " +
              doubleToStringX(m_timer.maxNoHeart(), 4) + " s: deadflags posted");
}

bool PDeadManPost::buildReport() {
  auto line = [this](const std::string& label, const std::string& value) {
    m_msgs << std::setw(16) << label << ": " << value << "\n";
  };
  const std::string rule(35, '-');
  m_msgs << "Configuration:\n" << rule << "\n";
  line("heart_var", m_heartbeat_var);
  line("max_noheart", doubleToStringX(m_timer.maxNoHeart(), 4));
  line("active_at_start", boolToString(m_timer.activeAtStart()));
  line("post_policy", postPolicyText(m_timer.policy()));
  line("deadflags", "(" + std::to_string(m_deadflags.size()) + ")");
  for (size_t i = 0; i < m_deadflags.size(); ++i)
    m_msgs << std::setw(18) << "[" + std::to_string(i + 1) + "]"
           << " " << m_deadflags[i].text() << "\n";
  m_msgs << "\nState:\n" << rule << "\n";
  auto shown = [](std::optional<double> v) { return v ? doubleToStringX(*v, 4) : "N/A"; };
  line("Elapsed Time", shown(m_timer.elapsed(m_curr_time)));
  line("Time Remaining", shown(m_timer.remaining(m_curr_time)));
  line("Heartbeats", std::to_string(m_timer.heartbeats()));
  line("Total Postings", std::to_string(m_timer.postings()));
  return true;
}
