#include "MemWatch.h"

#include <algorithm>

#include "MBUtils.h"

namespace {
bool named(const std::vector<std::string>& list, const std::string& app) {
  return std::any_of(list.begin(), list.end(),
                     [&](const std::string& a) { return MOOSStrCmp(a, app); });
}
}  // namespace

bool MemWatch::watched(const std::string& app) const {
  if (named(m_ignore, app)) return false;
  return m_watch_only.empty() || named(m_watch_only, app);
}

std::vector<std::string> MemWatch::onClients(const std::string& db_clients) {
  std::vector<std::string> fresh;
  for (const std::string& raw : parseString(db_clients, ',')) {
    const std::string client = stripBlankEnds(raw);
    if (client.empty()) continue;
    const std::string var = toupper(client) + "_PID";
    if (std::find(m_pid_vars.begin(), m_pid_vars.end(), var) != m_pid_vars.end()) continue;
    m_pid_vars.push_back(var);
    fresh.push_back(var);
  }
  return fresh;
}

void MemWatch::onPid(const std::string& app, double pid) {
  if (!watched(app) || pid <= 0) return;
  auto it = std::find_if(m_apps.begin(), m_apps.end(),
                         [&](const WatchedMemory& w) { return w.app == app; });
  if (it == m_apps.end()) {
    m_apps.push_back({app});
    it = m_apps.end() - 1;
  }
  if (it->pid != static_cast<long>(pid)) *it = WatchedMemory{app, static_cast<long>(pid)};
}

std::vector<MemPost> MemWatch::sample(double now) {
  std::vector<MemPost> posts;
  if (m_last_round && now - *m_last_round < m_gap) return posts;
  m_last_round = now;
  for (WatchedMemory& w : m_apps) {
    const ProcessMemory m = m_read(w.pid);
    w.gone = m.rss_kb < 0;
    if (w.gone) continue;
    w.delta_kb = w.rss_kb < 0 ? 0 : m.rss_kb - w.rss_kb;
    w.rss_kb = m.rss_kb;
    posts.push_back({toupper(w.app) + "_MEM", static_cast<double>(m.rss_kb)});
  }
  return posts;
}
