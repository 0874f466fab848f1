#include "UProcessWatch.h"

#include <iomanip>

#include "MBUtils.h"
#include "RunLine.h"

namespace {
std::string warningText(const std::string& proc) { return "Process [ " + proc + " ] is missing."; }
}  // namespace

UProcessWatch::UProcessWatch() {
  SetAppSynopsis(
      "uProcessWatch watches the DB_CLIENTS list for the processes on its watch list and "
      "reports missing ones in PROC_WATCH_SUMMARY, PROC_WATCH_EVENT and appcast warnings.");
  Params()
      .add("watch_all", "true|false|antler|dbclients", "true",
           "watch every process of the Antler block and/or of DB_CLIENTS",
           [this](const std::string& v, std::string& why) {
             auto mode = parseWatchAll(v);
             if (!mode) return why = "expected true, false, antler or dbclients", false;
             m_watch_all = *mode;
             return true;
           })
      .add(
          "watch", "proc[*][:VAR], ...", "none", "processes to watch (VAR: true/false presence)",
          [this](const std::string& v, std::string& why) {
            auto patterns = parseWatchPatterns(v, true, why);
            if (!patterns) return false;
            m_watch_patterns.insert(m_watch_patterns.end(), patterns->begin(), patterns->end());
            return true;
          },
          true)
      .add(
          "nowatch", "proc[*], ...", "none", "processes not to watch (watch wins)",
          [this](const std::string& v, std::string& why) {
            auto patterns = parseWatchPatterns(v, false, why);
            if (!patterns) return false;
            m_nowatch_patterns.insert(m_nowatch_patterns.end(), patterns->begin(), patterns->end());
            return true;
          },
          true)
      .add("allow_retractions", m_allow_retractions,
           "retract a missing-process run warning when the process returns")
      .add("summary_wait", m_summary_wait,
           "post PROC_WATCH_SUMMARY at least every N seconds; negative: only on change")
      .add(
          "post_mapping", "VAR, NEWVAR", "none", "post VAR under the name NEWVAR",
          [this](const std::string& v, std::string& why) {
            std::string rest = v;
            const std::string from = stripBlankEnds(biteStringX(rest, ','));
            const std::string to = stripBlankEnds(rest);
            if (from.empty() || to.empty() || to.find(',') != std::string::npos)
              return why = "expected post_mapping = VAR, NEWVAR", false;
            m_post_mapping[from] = to;
            return true;
          },
          true);
  Interface()
      .subscribes("DB_CLIENTS", "the clients connected to the MOOSDB")
      .subscribes("EXITED_NORMALLY", "a process excusing its own exit")
      .subscribes("<PROCNAME>_STATUS", "the CPU load each process reports")
      .publishes("PROC_WATCH_EVENT", "a watched process came, left or returned")
      .publishes("PROC_WATCH_SUMMARY", "\"All Present\" or \"AWOL: a,b\"")
      .publishes("PROC_WATCH_FULL_SUMMARY", "\"name(connects/disconnects),...\"")
      .publishes("PROC_WATCH_TIME_WARP", "the time warp uProcessWatch runs at")
      .publishes("<watch VAR>", "true/false: the process of `watch = proc : VAR` is present");
}

bool UProcessWatch::OnStartUp() {
  AppCastingMOOSApp::OnStartUp();
  m_watch.setSelf(GetAppName());
  m_watch.setWatchAll(m_watch_all);
  for (const WatchPattern& p : m_nowatch_patterns) m_watch.addNoWatch(p);
  for (const WatchPattern& p : m_watch_patterns) m_watch.addWatch(p);
  m_watch.setAntlerList(readAntlerList());
  registerVariables();
  return true;
}

// The MOOS names of the mission's `Run =` lines; the ANTLER block is pAntler's, so lines it
// cannot launch are its warnings, not ours. The MOOSDB is no client of itself and never in
// DB_CLIENTS, and the watcher does not watch itself, so neither is listed (as in Figure 164).
std::vector<std::string> UProcessWatch::readAntlerList() {
  std::vector<std::string> names;
  for (const ConfigParam& p : m_MissionReader.GetConfigurationWithLines("ANTLER")) {
    if (!MOOSStrCmp(p.name, "run")) continue;
    auto run = parseRunLine(p.value, p.line).run;
    if (!run || run->inhibit_moos_params) continue;
    if (run->moos_name != "MOOSDB" && run->moos_name != GetAppName())
      names.push_back(run->moos_name);
  }
  return names;
}

bool UProcessWatch::OnConnectToServer() {
  AppCastingMOOSApp::OnConnectToServer();
  registerVariables();
  Notify(mapped("PROC_WATCH_TIME_WARP"), GetMOOSTimeWarp());
  return true;
}

void UProcessWatch::registerVariables() {
  Register("DB_CLIENTS", 0);
  Register("EXITED_NORMALLY", 0);
  Register("*_STATUS", "*", 0);
}

bool UProcessWatch::OnNewMail(MOOSMSG_LIST& mail) {
  AppCastingMOOSApp::OnNewMail(mail);
  for (const CMOOSMsg& msg : mail) {
    const std::string& key = msg.GetKey();
    if (key == "DB_CLIENTS")
      handleClients(msg.GetAsString());
    else if (key == "EXITED_NORMALLY")
      handleExcuse(msg);
    else if (key.size() > 7 && key.compare(key.size() - 7, 7, "_STATUS") == 0)
      handleStatus(msg);
  }
  return true;
}

void UProcessWatch::handleClients(const std::string& db_clients) {
  for (const WatchEvent& e : m_watch.updateClients(db_clients)) {
    post("PROC_WATCH_EVENT", e.text());
    if (e.kind == WatchEvent::Kind::Present)
      reportEvent("Noted to be present: [" + e.proc + "]");
    else
      reportEvent("PROC_WATCH_EVENT: " + e.text());
  }
  updateWarnings();
  postSummaries();
}

void UProcessWatch::handleExcuse(const CMOOSMsg& msg) {
  const std::string proc = stripBlankEnds(msg.GetAsString());
  if (!m_watch.excuse(proc, msg.GetSource()))
    reportRunWarning("EXITED_NORMALLY=" + proc + " from " + msg.GetSource() +
                     " ignored: expected a watched process naming itself");
}

// <PROC>_STATUS is the upper-cased app name, so the process is told by the posting's source.
void UProcessWatch::handleStatus(const CMOOSMsg& msg) {
  std::string load;
  double value = 0;
  if (tokParse(msg.GetAsString(), "cpuload", ',', '=', load) && setDoubleOnString(value, load))
    m_watch.noteCpuLoad(msg.GetSource(), value);
}

void UProcessWatch::updateWarnings() {
  for (const WatchedProc& w : m_watch.procs()) {
    bool& warned = m_warned[w.name];
    if (w.missing() && !warned) {
      reportRunWarning(warningText(w.name));
      warned = true;
    } else if (!w.missing() && warned && m_allow_retractions) {
      retractRunWarning(warningText(w.name));
      warned = false;
    }
  }
}

void UProcessWatch::postSummaries() {
  const std::string summary = m_watch.summary();
  if (m_posted["PROC_WATCH_SUMMARY"] != summary) {
    post("PROC_WATCH_SUMMARY", summary);
    m_summary_time = MOOSTime();
  }
  const std::string full = m_watch.fullSummary();
  if (!full.empty() && m_posted["PROC_WATCH_FULL_SUMMARY"] != full)
    post("PROC_WATCH_FULL_SUMMARY", full);
  for (const WatchedProc& w : m_watch.procs()) {
    if (w.var.empty()) continue;
    const std::string present = boolToString(w.present);
    if (m_posted[w.var] != present) post(w.var, present);
  }
}

std::string UProcessWatch::mapped(const std::string& var) const {
  auto it = m_post_mapping.find(var);
  return it == m_post_mapping.end() ? var : it->second;
}

void UProcessWatch::post(const std::string& var, const std::string& value) {
  Notify(mapped(var), value);
  m_posted[var] = value;
}

bool UProcessWatch::Iterate() {
  AppCastingMOOSApp::Iterate();
  // The heartbeat: the unchanged summary again once summary_wait has passed.
  if (m_summary_wait > 0 && m_watch.clientsSeen() && m_summary_time >= 0 &&
      m_curr_time - m_summary_time >= m_summary_wait) {
    post("PROC_WATCH_SUMMARY", m_watch.summary());
    m_summary_time = m_curr_time;
  }
  AppCastingMOOSApp::PostReport();
  return true;
}

bool UProcessWatch::buildReport() {
  m_msgs << "Summary: " << (m_watch.clientsSeen() ? m_watch.summary() : "(no DB_CLIENTS yet)")
         << "\n\n";
  m_msgs << "Antler List: ";
  const std::vector<std::string>& antler = m_watch.antlerList();
  for (size_t i = 0; i < antler.size(); ++i) m_msgs << (i ? "," : "") << antler[i];
  m_msgs << "\n\n";
  auto row = [this](const std::string& a, const std::string& b, const std::string& c,
                    const std::string& d, const std::string& e) {
    m_msgs << std::left << std::setw(20) << a << std::setw(14) << b << std::setw(9) << c
           << std::setw(10) << d << e << "\n";
  };
  row("ProcName", "Watch Reason", "Status", "Current", "Max");
  row("", "", "", "CPU Load", "CPU Load");
  row("--------", "------------", "------", "--------", "--------");
  for (const WatchedProc& w : m_watch.procs())
    row(w.name, w.reasons(), w.status(), w.cpu_load ? doubleToStringX(*w.cpu_load, 2) : "-",
        w.cpu_load ? doubleToStringX(w.max_cpu_load, 2) : "-");
  return true;
}
