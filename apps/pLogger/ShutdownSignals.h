// SIGINT, SIGTERM and SIGQUIT, caught on a thread of their own so the handler may do real
// work (a signal handler proper may not lock or allocate). Construct it in main() before
// any other thread exists: the signals are blocked in every thread created afterwards and
// delivered only to sigwait() here.
#pragma once

#include <atomic>
#include <functional>
#include <thread>

class ShutdownSignals {
 public:
  // `on_signal` runs on the signal thread, once per signal received.
  explicit ShutdownSignals(std::function<void(int signal)> on_signal);
  ~ShutdownSignals();
  ShutdownSignals(const ShutdownSignals&) = delete;
  ShutdownSignals& operator=(const ShutdownSignals&) = delete;

 private:
  std::function<void(int)> on_signal_;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
};
