// A lock-step app's mail between ticks (docs/lockstep.md). The DB pushes a participant's
// mail, then the LOCKSTEP_TICK that grants its next tick; anything the DB sends after the
// tick (the answer to a registration made during it, say) belongs to the tick after. Fetched
// mail is held here and split at each tick, so a tick's mail is exactly what came before it.
#pragma once

#include <optional>

#include "MOOSMsg.h"

class LockStepInbox {
 public:
  // Appends `fetched` (moved out of it).
  void add(MOOSMSG_LIST& fetched);
  // The first tick held: its time, with the mail before it moved to the end of `mail`.
  std::optional<double> takeTick(MOOSMSG_LIST& mail);
  bool empty() const { return held_.empty(); }

 private:
  MOOSMSG_LIST held_;
};
