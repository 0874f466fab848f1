// The hub LCM's tcpq provider connects to (LCM ships only a Java one): clients send
// PUBLISH, SUBSCRIBE and UNSUBSCRIBE records; the hub forwards each publish, once, to every
// client with a subscription whose regex matches the whole channel (the publisher
// included, as udpm loops back). Protocol in docs/pshare.md, "tcpq hub". Boost.Asio stays
// in TcpqHub.cpp.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

struct TcpqHubStats {
  uint64_t clients = 0;    // connected now
  uint64_t published = 0;  // PUBLISH records received
  uint64_t forwarded = 0;  // records sent on to clients
  uint64_t dropped = 0;    // not sent: the client's queue was over its limit
};

class TcpqHub {
 public:
  // Listens on address:port (port 0: the kernel picks; see port()). Throws
  // std::runtime_error if it cannot listen.
  TcpqHub(const std::string& address, uint16_t port);
  ~TcpqHub();  // stops and joins the hub's thread
  TcpqHub(const TcpqHub&) = delete;
  TcpqHub& operator=(const TcpqHub&) = delete;

  uint16_t port() const;
  TcpqHubStats stats() const;
  // Blocks until stop() (from another thread or a signal handler's thread).
  void wait();
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};
