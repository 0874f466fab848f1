// The MOOSDB's network side: one Boost.Asio event loop serving every client over TCP
// (spec §3-§6) in front of a DBCore. Asio stays inside DBServer.cpp; this header is plain.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include "DBCore.h"

namespace moos::db {

struct DBServerOptions {
  std::string host = "0.0.0.0";
  int port = 9000;                      // 0 = let the kernel pick a free port
  double client_timeout = 5.0;          // real seconds of silence before a client is dropped
  double handshake_timeout = 5.0;       // real seconds for banner + handshake packet
  size_t max_message_size = 64u << 20;  // bytes; larger packets close the connection
  double status_period = 2.0;           // MOOS (warped) seconds between DB_* refreshes
  // Real seconds the loop keeps polling, awake, after handling something (0 = sleep at
  // once): lower latency for a core's worth of CPU while traffic is steady.
  double busy_poll_seconds = 0;
  DBCoreOptions core;
};

class DBServer {
 public:
  // `log` receives one line per event worth telling an operator (connects, refusals, drops).
  DBServer(DBServerOptions options, std::function<void(const std::string&)> log);
  ~DBServer();
  DBServer(const DBServer&) = delete;
  DBServer& operator=(const DBServer&) = delete;

  // Binds and listens; returns the port, or 0 with `error` set.
  int listen(std::string& error);
  // Runs the event loop until stop() or SIGINT/SIGTERM.
  void run();
  // Thread-safe.
  void stop();

 private:
  class Impl;
  friend class Connection;  // the per-socket half of Impl, in DBServer.cpp
  std::unique_ptr<Impl> impl_;
};

}  // namespace moos::db
