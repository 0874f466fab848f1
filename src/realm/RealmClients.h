// pRealm's clients and what it owes them (users guide 68.4.3, 68.6, 68.8). Each client
// (the `client=` of its REALMCAST_REQ) has one standing request, replaced by its next one,
// honoured for its duration of real time:
//   - a channel request gets a realmcast at once and then one every relcast_interval, as
//     long as the next interval still ends within the request (so a 5 s request at 0.8 s
//     gives the guide's six realmcasts);
//   - a watch request (vars=...) gets one WATCHCAST per variable at once, then one whenever
//     the variable is written again, no more often than relcast_interval per variable.
// It also keeps the appcast's history: the five most recent runs of casts (successive
// casts to one client with one content count as one run) and the totals.
#pragma once

#include <deque>
#include <map>
#include <string>
#include <vector>

#include "RealmCastRequest.h"

class RealmClients {
 public:
  static constexpr size_t kRecentRuns = 5;

  struct Active {
    std::string client;
    double remaining = 0;  // real seconds
    std::string content;
  };
  struct Run {
    unsigned count = 0;
    double time = 0;  // local (since pRealm started) time of its latest cast
    std::string client;
    std::string content;
  };

  // Records a request received at `now`; true if it asks for other content than this
  // client's previous request (the appcast reports that as an event).
  bool add(const RealmCastRequest& request, double now);

  // The channel requests due a realmcast at `now`, marked as served.
  std::vector<RealmCastRequest> dueRealmCasts(double now, double interval);
  // Mail for `var` arrived: a watched variable is owed a new watchcast.
  void noteMail(const std::string& var);
  struct WatchDue {
    std::string var;
    std::string client;   // a client watching it (the first by name)
    std::string content;  // that client's request, for the appcast
  };
  // The watched variables due a watchcast at `now`, marked as served.
  std::vector<WatchDue> dueWatchCasts(double now, double interval);

  // For the appcast: a cast went out (local time `when`).
  void noteCast(const std::string& client, const std::string& content, bool watch, double when);
  std::vector<Active> active(double now) const;
  const std::deque<Run>& recentRuns() const { return runs_; }
  unsigned realmCastCount() const { return realmcasts_; }
  unsigned watchCastCount() const { return watchcasts_; }

 private:
  struct Entry {
    RealmCastRequest request;
    double expires = 0;
    double last_cast = -1;  // when the last cast was due (its place on the grid)
  };
  struct Watched {
    bool owed = false;
    double last_cast = -1;
  };
  std::map<std::string, Entry> clients_;
  std::map<std::string, Watched> watched_;
  std::deque<Run> runs_;
  unsigned realmcasts_ = 0;
  unsigned watchcasts_ = 0;
};
