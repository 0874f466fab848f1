#include "UMemWatch.h"

#include "MBUtils.h"
#include "ReportTable.h"

namespace {
std::string listText(const std::vector<std::string>& apps) {
  std::string out;
  for (const std::string& a : apps) out += (out.empty() ? "" : ",") + a;
  return out.empty() ? "None" : out;
}

// "a,b" (repeatable) into `add`.
ParamTable::Handler appList(std::function<void(const std::string&)> add) {
  return [add](const std::string& v, std::string&) {
    for (const std::string& part : parseString(v, ','))
      if (std::string app = stripBlankEnds(part); !app.empty()) add(app);
    return true;
  };
}
}  // namespace

ProcessMemory UMemWatch::procStatusReader(long pid) {
  return readProcessMemory("/proc/" + std::to_string(pid) + "/status");
}

UMemWatch::UMemWatch(MemWatch::Reader reader) : m_watch(std::move(reader)) {
  SetAppSynopsis(
      "uMemWatch posts <APP>_MEM, the resident memory in kB of each watched app that posts "
      "its process id on <APP>_PID, every absolute_time_gap seconds of real time.");
  Params()
      .add("absolute_time_gap", "double > 0", "1", "real seconds between two memory readings",
           [this](const std::string& v, std::string& why) {
             if (setPosDoubleOnString(m_gap, v)) return true;
             return why = "expected a number > 0", false;
           })
      .add("watch_only", "app, app...", "all", "watch only these apps (repeatable)",
           appList([this](const std::string& app) { m_watch.addWatchOnly(app); }), true)
      .add("ignore", "app, app...", "none", "never watch these apps (repeatable)",
           appList([this](const std::string& app) { m_watch.addIgnore(app); }), true);
  Interface()
      .subscribes("DB_CLIENTS", "the apps connected")
      .subscribes("<APP>_PID", "each connected app's process id, when it posts one")
      .publishes("<APP>_MEM", "resident memory of a watched app, kB");
}

bool UMemWatch::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  m_watch.setGap(m_gap);
  registerVariables();
  return true;
}

bool UMemWatch::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  return true;
}

void UMemWatch::registerVariables() {
  Register("DB_CLIENTS", 0);
  for (const std::string& var : m_pid_vars) Register(var, 0);
}

bool UMemWatch::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  for (const CMOOSMsg& msg : mail) {
    const std::string& key = msg.GetKey();
    if (key == "DB_CLIENTS") {
      for (const std::string& var : m_watch.onClients(msg.GetString())) {
        Register(var, 0);
        m_pid_vars.push_back(var);
      }
    } else if (strEnds(key, "_PID") && msg.IsDouble()) {
      m_watch.onPid(msg.GetSource(), msg.GetDouble());
    }
  }
  return true;
}

bool UMemWatch::Iterate() {
  AppCastingMOOSApp::Iterate();
  for (const MemPost& p : m_watch.sample(MOOSPacingTime())) Notify(p.var, p.kb);
  AppCastingMOOSApp::PostReport();
  return true;
}

bool UMemWatch::buildReport() {
  m_msgs << "Configuration:\n"
         << "  Watch Only Apps: " << listText(m_watch.watchOnly()) << "\n"
         << "      Ignore Apps: " << listText(m_watch.ignored()) << "\n"
         << "Absolute Time Gap: " << doubleToStringX(m_watch.gap(), 4) << "\n\n";
  ReportTable table({{"App", "PID", "Memory(kB)", "Delta"}});
  for (const WatchedMemory& w : m_watch.apps())
    table.addRow({w.app, std::to_string(w.pid),
                  w.gone ? "gone" : (w.rss_kb < 0 ? "-" : std::to_string(w.rss_kb)),
                  std::to_string(w.delta_kb)});
  m_msgs << table.text() << "\nWarp: " << doubleToStringX(GetMOOSTimeWarp(), 4) << "\n";
  return true;
}
