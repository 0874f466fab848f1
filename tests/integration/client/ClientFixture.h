// Helpers for the client integration tests: a client started against a port, and waiting
// for mail by condition (never by fixed sleeps).
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <thread>

#include "MOOSAsyncCommClient.h"

namespace moos::test {

// What startClient runs with, for a test that changes some of it before Run().
inline MOOSClientOptions testClientOptions(const std::string& name, int port) {
  MOOSClientOptions o;
  o.host = "127.0.0.1";
  o.port = port;
  o.name = name;
  o.quiet = true;
  return o;
}

inline std::unique_ptr<MOOSAsyncCommClient> startClient(const std::string& name, int port) {
  auto c = std::make_unique<MOOSAsyncCommClient>();
  c->Run(testClientOptions(name, port));
  return c;
}

// Fetches mail into `mail` until `done(mail)` holds or `timeout_s` passes.
inline bool collectUntil(MOOSComms& c, MOOSMSG_LIST& mail,
                         const std::function<bool(const MOOSMSG_LIST&)>& done,
                         double timeout_s = 5) {
  auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (true) {
    c.Fetch(mail);
    if (done(mail)) return true;
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

inline size_t countKey(const MOOSMSG_LIST& mail, const std::string& key) {
  size_t n = 0;
  for (const CMOOSMsg& m : mail) n += m.GetKey() == key;
  return n;
}

inline bool waitFor(const std::function<bool()>& cond, double timeout_s = 5) {
  auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!cond()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace moos::test
