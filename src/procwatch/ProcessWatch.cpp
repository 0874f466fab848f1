#include "ProcessWatch.h"

#include <algorithm>

#include "MBUtils.h"

std::optional<WatchAll> parseWatchAll(const std::string& value) {
  const std::string v = tolower(stripBlankEnds(value));
  if (v == "true") return WatchAll::All;
  if (v == "false") return WatchAll::None;
  if (v == "antler") return WatchAll::Antler;
  if (v == "dbclients") return WatchAll::DBClients;
  return std::nullopt;
}

std::string WatchedProc::status() const {
  if (present) return "OK";
  return excused ? "EXCUSED" : "MISSING";
}

std::string WatchedProc::reasons() const {
  std::string r;
  for (const auto& [on, tag] : {std::pair{antler, "ANT"}, {watch, "WATCH"}, {db, "DB"}})
    if (on) r += (r.empty() ? "" : " ") + std::string(tag);
  return r;
}

// As the original 24.8 posts them (its fixture logs: "Noted to be present: [uPokeDB]",
// "Process [pHelmIvP] is missing.", "Resurrected: [pHelmIvP]"); the guide's older
// "has died!!!!" is not what it writes.
std::string WatchEvent::text() const {
  switch (kind) {
    case Kind::Present:
      return "Noted to be present: [" + proc + "]";
    case Kind::Died:
      return "Process [" + proc + "] is missing.";
    case Kind::Resurrected:
      return "Resurrected: [" + proc + "]";
    case Kind::Excused:
      return "Process [" + proc + "] is gone but excused.";
  }
  return proc;
}

// A named (not prefix) `watch` is on the list from the start, so it is missing until seen.
void ProcessWatch::addWatch(const WatchPattern& p) {
  m_watch.push_back(p);
  if (p.prefix || p.name == m_self) return;
  WatchedProc& w = add(p.name);
  w.watch = true;
  if (!p.var.empty()) w.var = p.var;
}

void ProcessWatch::setAntlerList(const std::vector<std::string>& names) {
  m_antler = names;
  for (const std::string& name : names) {
    if (WatchedProc* w = find(name)) {
      w->antler = true;
    } else if (name != m_self && watched(name, true, false)) {
      add(name).antler = true;
    }
  }
}

const WatchPattern* ProcessWatch::explicitWatch(const std::string& name) const {
  auto it = std::find_if(m_watch.begin(), m_watch.end(),
                         [&](const WatchPattern& p) { return p.matches(name); });
  return it == m_watch.end() ? nullptr : &*it;
}

bool ProcessWatch::watched(const std::string& name, bool antler, bool db) const {
  if (explicitWatch(name)) return true;
  if (std::any_of(m_nowatch.begin(), m_nowatch.end(),
                  [&](const WatchPattern& p) { return p.matches(name); }))
    return false;
  const bool ant_mode = m_mode == WatchAll::All || m_mode == WatchAll::Antler;
  const bool db_mode = m_mode == WatchAll::All || m_mode == WatchAll::DBClients;
  return (antler && ant_mode) || (db && db_mode);
}

WatchedProc* ProcessWatch::find(const std::string& name) {
  auto it = std::find_if(m_procs.begin(), m_procs.end(),
                         [&](const WatchedProc& w) { return w.name == name; });
  return it == m_procs.end() ? nullptr : &*it;
}

WatchedProc& ProcessWatch::add(const std::string& name) {
  WatchedProc w;
  w.name = name;
  w.watch = explicitWatch(name) != nullptr;
  w.antler = std::find(m_antler.begin(), m_antler.end(), name) != m_antler.end();
  m_procs.push_back(w);
  return m_procs.back();
}

std::vector<WatchEvent> ProcessWatch::updateClients(const std::string& db_clients) {
  std::vector<std::string> clients;
  for (const std::string& c : parseString(db_clients, ',')) {
    const std::string name = stripBlankEnds(c);
    if (!name.empty() && name != m_self) clients.push_back(name);
  }
  m_clients_seen = true;
  std::vector<WatchEvent> events;
  for (const std::string& name : clients) {
    WatchedProc* w = find(name);
    if (!w) {
      const bool antler = std::find(m_antler.begin(), m_antler.end(), name) != m_antler.end();
      if (!watched(name, antler, true)) continue;
      w = &add(name);
    }
    w->db = true;
    if (w->present) continue;
    w->present = true;
    w->excused = false;
    events.push_back(
        {w->connects == 0 ? WatchEvent::Kind::Present : WatchEvent::Kind::Resurrected, name});
    ++w->connects;
  }
  for (WatchedProc& w : m_procs) {
    if (!w.present || std::find(clients.begin(), clients.end(), w.name) != clients.end()) continue;
    w.present = false;
    ++w.disconnects;
    events.push_back({w.excused ? WatchEvent::Kind::Excused : WatchEvent::Kind::Died, w.name});
  }
  return events;
}

bool ProcessWatch::excuse(const std::string& proc, const std::string& source) {
  const std::string name = stripBlankEnds(proc);
  WatchedProc* w = find(name);
  if (!w || name != source) return false;
  w->excused = true;
  return true;
}

void ProcessWatch::noteCpuLoad(const std::string& proc, double load) {
  WatchedProc* w = find(proc);
  if (!w) return;
  w->cpu_load = load;
  w->max_cpu_load = std::max(w->max_cpu_load, load);
}

std::vector<std::string> ProcessWatch::missing() const {
  std::vector<std::string> out;
  for (const WatchedProc& w : m_procs)
    if (w.missing()) out.push_back(w.name);
  return out;
}

std::string ProcessWatch::summary() const {
  const std::vector<std::string> awol = missing();
  if (awol.empty()) return "All Present";
  std::string s = "AWOL: ";
  for (size_t i = 0; i < awol.size(); ++i) s += (i ? "," : "") + awol[i];
  return s;
}

std::string ProcessWatch::fullSummary() const {
  std::string s;
  for (const WatchedProc& w : m_procs) {
    if (!s.empty()) s += ",";
    s += w.name + "(" + std::to_string(w.connects) + "/" + std::to_string(w.disconnects) + ")";
  }
  return s;
}
