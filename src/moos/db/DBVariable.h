// One variable of the store (spec §7.1): its locked type, the last accepted write and who
// subscribes to it. Records are created by the first NOTIFY or REGISTER naming them and
// live as long as the DB.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "DBClient.h"
#include "MOOSMsg.h"

namespace moos::db {

struct Subscription {
  DBClient* client;
  double interval = 0;  // of the explicit REGISTER
  double filter_interval = 0;
  double last_sent = -1e300;
  bool registered = false;  // by REGISTER (or a wildcard REGISTER's initial match)
  bool via_filter = false;  // a wildcard filter matches the current writer

  bool active() const { return registered || via_filter; }
  double effectiveInterval() const { return registered ? interval : filter_interval; }
};

struct DBVariable {
  explicit DBVariable(std::string name_) : name(std::move(name_)) {}

  // Written since creation or the last DB_CLEAR; the next write locks the type anew.
  bool written() const { return written_at >= 0; }
  // The stored value: large values live in `shared_value` (and `last.m_sVal` is empty).
  const std::string& value() const { return shared_value ? *shared_value : last.m_sVal; }
  Subscription* find(const DBClient* c) {
    for (Subscription& s : subs)
      if (s.client == c) return &s;
    return nullptr;
  }
  Subscription& findOrAdd(DBClient* c) {
    if (Subscription* s = find(c)) return *s;
    subs.push_back({c});
    return subs.back();
  }
  // The IIR write-frequency estimate of spec §7.1, updated at most every 0.5 s.
  void updateFrequency(double now) {
    const double dt = now - freq_stamp;
    if (dt < 0.5) return;
    freq = dt > 10 ? 0 : 0.5 * freq + 0.5 * static_cast<double>(writes - writes_at_stamp) / dt;
    freq_stamp = now;
    writes_at_stamp = writes;
  }

  std::string name;
  // Locked by the first write after creation or DB_CLEAR; DB_CLEAR leaves the old letter
  // for the ALL answer, as the original does, until that write.
  char type = MOOS_NOT_SET;
  CMOOSMsg last;             // the last accepted write, as forwarded
  std::shared_ptr<const std::string> shared_value;  // its value, when held by reference
  double written_at = -1;                           // DB clock
  uint64_t writes = 0;
  double freq = 0;
  double freq_stamp = 0;
  uint64_t writes_at_stamp = 0;
  ClientId last_writer_id = 0;
  bool mismatch_logged = false;
  std::vector<Subscription> subs;
  // Which writer and filter generation `via_filter` was last computed for; recomputing
  // costs a pass over every stored filter, so it runs only when either changes.
  std::string filter_writer;
  uint64_t filter_generation = 0;
};

}  // namespace moos::db
