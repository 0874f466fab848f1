// The floor any MOOSDB is measured against: a relay that forwards raw bytes between the
// first two clients that connect to it, in both directions, without parsing anything. A
// DB does at least this much work per message (one receive, one send, one wake-up per
// hop), so "DB figure / relay figure" in the same run says how close the DB comes to what
// the machine's TCP stack allows, whatever the machine's load at the time.
#pragma once

#include <atomic>
#include <thread>

class ByteRelay {
 public:
  ByteRelay();  // listens on a free loopback port; throws if it cannot
  ~ByteRelay();
  ByteRelay(const ByteRelay&) = delete;
  ByteRelay& operator=(const ByteRelay&) = delete;

  int port() const { return port_; }

 private:
  void run();

  int listener_ = -1;
  int port_ = 0;
  int wake_[2] = {-1, -1};  // a pipe that tells run() to stop
  std::thread thread_;
};
