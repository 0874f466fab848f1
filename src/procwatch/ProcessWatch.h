// uProcessWatch's watch list (users guide 50.3): decides which processes are watched, follows
// their presence through successive DB_CLIENTS lists, and produces the event texts and the
// PROC_WATCH_SUMMARY / PROC_WATCH_FULL_SUMMARY values. Free of MOOS so it is unit-tested.
//
// A process is watched if an explicit `watch` pattern names it (inclusion beats exclusion),
// else not if a `nowatch` pattern names it, else if it is on the Antler list and watch_all
// is true or "antler", or it appeared in DB_CLIENTS and watch_all is true or "dbclients".
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "WatchPattern.h"

enum class WatchAll { All, Antler, DBClients, None };
// "true" / "false" / "antler" / "dbclients" (case-insensitive); nothing otherwise.
std::optional<WatchAll> parseWatchAll(const std::string& value);

struct WatchedProc {
  std::string name;
  bool antler = false;  // named in the Antler block (reason ANT)
  bool watch = false;   // named by a `watch` pattern (reason WATCH)
  bool db = false;      // seen in DB_CLIENTS (reason DB)
  std::string var;      // presence variable from `watch = name : VAR`
  bool present = false;
  bool excused = false;  // posted EXITED_NORMALLY itself; not missing once gone
  int connects = 0;
  int disconnects = 0;
  std::optional<double> cpu_load;  // latest, from <PROC>_STATUS
  double max_cpu_load = 0;

  bool missing() const { return !present && !excused; }
  std::string status() const;   // OK, MISSING or EXCUSED
  std::string reasons() const;  // e.g. "ANT WATCH DB"
};

struct WatchEvent {
  enum class Kind { Present, Died, Resurrected, Excused };
  Kind kind;
  std::string proc;
  std::string text() const;  // the PROC_WATCH_EVENT value
};

class ProcessWatch {
 public:
  void setWatchAll(WatchAll mode) { m_mode = mode; }
  void addWatch(const WatchPattern& p);
  void addNoWatch(const WatchPattern& p) { m_nowatch.push_back(p); }
  // The watcher itself: never put on its own list.
  void setSelf(const std::string& name) { m_self = name; }
  // The MOOS names of the Antler block's Run lines; call after the patterns are set.
  void setAntlerList(const std::vector<std::string>& names);

  // A DB_CLIENTS value ("a,b,c,"): updates presence, returns what changed, in list order.
  std::vector<WatchEvent> updateClients(const std::string& db_clients);
  // EXITED_NORMALLY = `proc` posted by `source`; false (and no excuse) unless they agree and
  // the process is watched.
  bool excuse(const std::string& proc, const std::string& source);
  void noteCpuLoad(const std::string& proc, double load);

  bool clientsSeen() const { return m_clients_seen; }
  const std::vector<WatchedProc>& procs() const { return m_procs; }
  const std::vector<std::string>& antlerList() const { return m_antler; }
  std::vector<std::string> missing() const;
  // "All Present" or "AWOL: pMarinePID,uSimMarine".
  std::string summary() const;
  // "pHelmIvP(1/0),uSimMarine(1/1)": connects / disconnects per watched process.
  std::string fullSummary() const;

 private:
  bool watched(const std::string& name, bool antler, bool db) const;
  const WatchPattern* explicitWatch(const std::string& name) const;
  WatchedProc* find(const std::string& name);
  WatchedProc& add(const std::string& name);

  WatchAll m_mode = WatchAll::All;
  std::vector<WatchPattern> m_watch;
  std::vector<WatchPattern> m_nowatch;
  std::string m_self;
  std::vector<std::string> m_antler;
  std::vector<WatchedProc> m_procs;  // in the order they were put on the list
  bool m_clients_seen = false;
};
