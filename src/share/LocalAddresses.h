// Whether an IPv4 address is this machine's: loopback, or one of its interfaces' addresses
// (re-read every few seconds, since DHCP and links come and go). A point frame names the
// host it was sent to; a listener takes only those that name it.
#pragma once

#include <chrono>
#include <mutex>
#include <set>
#include <string>

class LocalAddresses {
 public:
  bool isLocal(const std::string& ip);  // thread-safe

 private:
  void refresh();
  std::mutex mutex_;
  std::set<std::string> addresses_;
  std::chrono::steady_clock::time_point read_at_{};
  bool read_ = false;
};
