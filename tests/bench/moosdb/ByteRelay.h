// The floor any MOOSDB is measured against: a relay that forwards raw bytes between the
// first two clients that connect to it, in both directions, without parsing anything. A
// DB does at least this much work per message (one receive, one send, one wake-up per
// hop), so "DB figure / relay figure" in the same run says how close the DB comes to what
// the machine's TCP stack allows, whatever the machine's load at the time. It runs in a
// process of its own, as a DB does: switching between processes costs more than between
// threads of one (in this VM, a relay thread inside the benchmark is a third faster).
#pragma once

#include <sys/types.h>

class ByteRelay {
 public:
  ByteRelay();  // listens on a free loopback port and forks the relay; throws if it cannot
  ~ByteRelay();
  ByteRelay(const ByteRelay&) = delete;
  ByteRelay& operator=(const ByteRelay&) = delete;

  int port() const { return port_; }

 private:
  int port_ = 0;
  pid_t child_ = -1;
};
