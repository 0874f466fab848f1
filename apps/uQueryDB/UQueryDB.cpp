#include "UQueryDB.h"

#include <iostream>

#include "MBUtils.h"
#include "MOOSTime.h"

UQueryDB::UQueryDB() {
  SetMissionFileRequired(false);  // --host/--port suffice
  SetConfigBlockOptional();       // the conditions may all come from the command line
  SetLockStepObserver();          // polls a mission from outside: never holds up its clock
  SetAppFreq(20);                 // a script waits on it: answer quickly
  SetAppSynopsis(
      "uQueryDB connects to a MOOSDB and waits until its pass conditions hold (exit code 0), "
      "or until a fail condition holds or max_time passes (exit code 1). Conditions are logic "
      "conditions as in the helm and uTimerScript, from the uQueryDB block and the command "
      "line.");
  auto pass = [this](const std::string& v, std::string& why) {
    return m_query.addPassCondition(v, why);
  };
  Params()
      .add("pass_condition", "logic condition", "none", "must hold for a pass (repeatable)", pass,
           true)
      .add("condition", "logic condition", "none", "same as pass_condition", pass, true)
      .add(
          "fail_condition", "logic condition", "none", "fails the query at once when it holds",
          [this](const std::string& v, std::string& why) {
            return m_query.addFailCondition(v, why);
          },
          true)
      .add(
          "check_var", "VAR", "none", "shown in the report, not tested (repeatable)",
          [this](const std::string& v, std::string&) {
            m_query.addCheckVar(v);
            return true;
          },
          true)
      .add("max_time", m_max_time, "seconds (MOOS time) to wait; -1: as long as it takes");
  Interface()
      .subscribes("<condition variables>", "every variable the conditions and check_var name")
      .publishes("APPCAST", "its report, once, when it has the DB's values");
}

void UQueryDB::PrintHelp(std::ostream& out) const {
  AppCastingMOOSApp::PrintHelp(out);
  out << "\nOptions of uQueryDB (repeatable, added to the block's):\n"
      << "  --condition=<cond>, --pass=<cond>    a pass condition, e.g. \"DEPLOY = true\"\n"
      << "  --fail=<cond>                        a fail condition\n"
      << "  --check_var=<VAR>                    a variable shown in the report\n"
      << "  --max_time=<secs>, --wait=<secs>     give up after this long (exit code 1)\n"
      << "  --host=<IPAddress> --port=<PortNumber>  the MOOSDB (without a mission file)\n"
      << "\nExit codes:\n  0  the pass conditions hold (and no fail condition)\n"
      << "  1  a fail condition holds, or max_time passed\n"
      << "  2  interrupted first\n  3  could not run (bad condition, no port)\n"
      << "\nExample:\n"
      << "  uQueryDB alpha.moos --condition=\"MISSION_EVALUATED = true\" --max_time=600\n";
}

void UQueryDB::addCondition(const std::string& text, bool pass) {
  std::string why;
  const bool ok = pass ? m_query.addPassCondition(text, why) : m_query.addFailCondition(text, why);
  if (!ok) {
    std::cerr << GetAppName() << ": " << why << "\n";
    m_bad_config = true;
  }
}

bool UQueryDB::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  // Repeatable, in order: read from the arguments themselves (the parsed map keeps one each).
  for (const std::string& arg : CommandLine().args) {
    if (!strBegins(arg, "--") || arg.find('=') == std::string::npos) continue;
    std::string value = arg.substr(2);
    const std::string key = biteString(value, '=');
    if (key == "condition" || key == "pass" || key == "pass_condition") addCondition(value, true);
    if (key == "fail" || key == "fail_condition") addCondition(value, false);
    if (key == "check_var") m_query.addCheckVar(value);
    if (key == "max_time" || key == "wait") {
      if (!setDoubleOnString(m_max_time, value)) {
        std::cerr << GetAppName() << ": --" << key << "=" << value << " is not a number\n";
        m_bad_config = true;
      }
    }
  }
  if (m_bad_config) {
    m_exit = kCouldNotRun;
    return false;
  }
  return true;
}

bool UQueryDB::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  m_snapshot = false;
  for (const std::string& var : m_query.variables()) Register(var, 0);
  return true;
}

bool UQueryDB::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  for (const CMOOSMsg& m : mail) {
    if (m.IsDouble())
      m_query.onValue(m.GetKey(), m.GetDouble());
    else if (m.IsString())
      m_query.onValue(m.GetKey(), m.GetString());
  }
  return true;
}

void UQueryDB::decide(int code) {
  if (m_exit) return;
  m_exit = code;
  RequestQuit();
}

bool UQueryDB::Iterate() {
  AppCastingMOOSApp::Iterate();
  const double elapsed = MOOSTime() - GetAppStartTime();
  if (IsConnected() && !m_snapshot) {
    // The DB answers a request after the values it sent for our registrations, so with the
    // answer in, the first verdict is about what the DB holds, not about mail still on its way
    // (without an answer, the mail so far is what there is).
    MOOSMSG_LIST answers;
    ServerRequest("VAR_SUMMARY", answers, 2.0);
    m_snapshot = true;
  } else if (m_snapshot) {
    const DBQuery::Result r = m_query.evaluate();
    if (r.verdict == DBQuery::Verdict::Pass) decide(kPass);
    if (r.verdict == DBQuery::Verdict::Fail) decide(kFail);
  }
  if (!m_exit && m_max_time >= 0 && elapsed > m_max_time) decide(kFail);
  AppCastingMOOSApp::PostReport(m_exit ? "now" : "");
  return true;
}

bool UQueryDB::buildReport() {
  // The one appcast the original publishes carries the verdict on the DB's values.
  if (!m_snapshot && !m_exit) return false;
  DBQuery::ReportState s;
  s.host = GetServerHost();
  s.port = GetServerPort();
  if (m_max_time >= 0) s.max_time = m_max_time;
  s.start_time = GetAppStartTime();
  s.now = MOOSTime();
  s.exit_value = m_exit.value_or(-1);
  m_msgs << m_query.report(s);
  return true;
}
