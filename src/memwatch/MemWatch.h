// uMemWatch's bookkeeping, free of MOOS. Apps learn of each other's process ids the way the
// original's do: an app posts <APP>_PID (pHelmIvP, pNodeReporter... in the original's
// logs), and uMemWatch subscribes to <APP>_PID for every client in DB_CLIENTS. Every
// absolute_time_gap seconds of real time each watched app with a known pid has its resident
// memory read (by the reader given, /proc/<pid>/status in the app) and posted as
// <APP>_MEM, in kB. watch_only (when given) names the only apps watched; ignore names apps
// never watched.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ProcessMonitor.h"

struct WatchedMemory {
  std::string app;
  long pid = -1;
  long rss_kb = -1;   // the last reading (-1 before any, or when it failed)
  long delta_kb = 0;  // change since the reading before
  bool gone = false;  // the last reading failed: no such process
};

struct MemPost {
  std::string var;  // <APP>_MEM
  double kb = 0;
};

class MemWatch {
 public:
  using Reader = std::function<ProcessMemory(long pid)>;
  explicit MemWatch(Reader reader) : m_read(std::move(reader)) {}

  void setGap(double seconds) { m_gap = seconds; }
  double gap() const { return m_gap; }
  void addWatchOnly(const std::string& app) { m_watch_only.push_back(app); }
  void addIgnore(const std::string& app) { m_ignore.push_back(app); }
  const std::vector<std::string>& watchOnly() const { return m_watch_only; }
  const std::vector<std::string>& ignored() const { return m_ignore; }
  bool watched(const std::string& app) const;

  // A DB_CLIENTS value: the <APP>_PID variables not asked for yet, to subscribe to.
  std::vector<std::string> onClients(const std::string& db_clients);
  // <APP>_PID posted by `app`.
  void onPid(const std::string& app, double pid);
  // The posts due at real time `now` (none before a gap has passed since the last round).
  std::vector<MemPost> sample(double now);

  const std::vector<WatchedMemory>& apps() const { return m_apps; }

 private:
  Reader m_read;
  double m_gap = 1;
  std::vector<std::string> m_watch_only;
  std::vector<std::string> m_ignore;
  std::vector<std::string> m_pid_vars;  // subscribed already
  std::vector<WatchedMemory> m_apps;    // watched apps with a pid, in the order they came
  std::optional<double> m_last_round;
};
