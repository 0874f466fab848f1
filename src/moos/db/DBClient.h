// What the DB keeps about one connected client (spec §7): its name and kind, the mail it is
// owed, what it publishes and the wildcard filters it stored.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "ClientOutbox.h"
#include "TimingStats.h"

namespace moos::db {

using ClientId = uint64_t;

struct WildcardFilter {
  std::string app_pattern;
  std::string var_pattern;
  double interval = 0;
};

struct DBClient {
  DBClient(ClientId id_, std::string name_, bool async_)
      : id(id_), name(std::move(name_)), async(async_), outbox(!async_) {}

  ClientId id;
  std::string name;
  bool async;         // V10 client: TIMING echoes and pushed mail
  double pacing = 0;  // TIMING echo dval2 from --response
  ClientOutbox outbox;
  bool dirty = false;               // has bytes for the socket; listed in DBCore::dirty_
  bool cut_off = false;             // went over its queue bound; the server closes it
  std::set<std::string> published;  // sorted for the summaries
  std::vector<WildcardFilter> filters;
  TimingStats timing;
  // Lock-step (docs/lockstep.md): decided by the client's first packet after the welcome.
  enum class StepRole : uint8_t { Undecided, Participant, Passive };
  StepRole step_role = StepRole::Undecided;
  // A participant's mail waits in its outbox until its next tick pushes it all in one write:
  // it reads mail only then anyway.
  bool hold_mail = false;
};

}  // namespace moos::db
