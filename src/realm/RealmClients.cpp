#include "RealmClients.h"

bool RealmClients::add(const RealmCastRequest& request, double now) {
  auto it = clients_.find(request.client);
  const bool changed = it == clients_.end() || it->second.request.content() != request.content();
  Entry& e = clients_[request.client];
  if (changed) e.last_cast = -1;  // new content: the first cast goes out at once
  e.request = request;
  e.expires = now + request.duration;
  if (request.isWatch() && changed)
    for (const std::string& v : request.vars) watched_[v].owed = true;
  return changed;
}

std::vector<RealmCastRequest> RealmClients::dueRealmCasts(double now, double interval) {
  std::vector<RealmCastRequest> due;
  for (auto& [client, e] : clients_) {
    if (e.request.isWatch() || now >= e.expires) continue;
    // Casts keep to a grid of `interval` from the first one (so ticks do not make them
    // drift), starting over after a pause longer than one interval.
    const double next = e.last_cast + interval;
    if (e.last_cast < 0) {
      e.last_cast = now;
    } else if (now >= next && next + interval <= e.expires) {
      e.last_cast = now - next > interval ? now : next;
    } else {
      continue;
    }
    due.push_back(e.request);
  }
  return due;
}

void RealmClients::noteMail(const std::string& var) {
  auto it = watched_.find(var);
  if (it != watched_.end()) it->second.owed = true;
}

std::vector<RealmClients::WatchDue> RealmClients::dueWatchCasts(double now, double interval) {
  std::map<std::string, const Entry*> watcher;  // var -> a client watching it now
  for (const auto& [client, e] : clients_)
    if (e.request.isWatch() && now < e.expires)
      for (const std::string& v : e.request.vars) watcher.emplace(v, &e);
  std::vector<WatchDue> due;
  for (const auto& [var, entry] : watcher) {
    Watched& w = watched_[var];
    if (w.owed && (w.last_cast < 0 || now - w.last_cast >= interval)) {
      w.owed = false;
      w.last_cast = now;
      due.push_back({var, entry->request.client, entry->request.content()});
    }
  }
  return due;
}

void RealmClients::noteCast(const std::string& client, const std::string& content, bool watch,
                            double when) {
  ++(watch ? watchcasts_ : realmcasts_);
  if (!runs_.empty() && runs_.front().client == client && runs_.front().content == content) {
    ++runs_.front().count;
    runs_.front().time = when;
    return;
  }
  runs_.push_front({1, when, client, content});
  if (runs_.size() > kRecentRuns) runs_.pop_back();
}

std::vector<RealmClients::Active> RealmClients::active(double now) const {
  std::vector<Active> out;
  for (const auto& [client, e] : clients_)
    if (now < e.expires) out.push_back({client, e.expires - now, e.request.content()});
  return out;
}
