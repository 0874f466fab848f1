#include "ShutdownSignals.h"

#include <pthread.h>
#include <signal.h>

namespace {

sigset_t shutdownSet() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGQUIT);
  return set;
}

}  // namespace

ShutdownSignals::ShutdownSignals(std::function<void(int)> on_signal)
    : on_signal_(std::move(on_signal)) {
  const sigset_t set = shutdownSet();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  thread_ = std::thread([this, set] {
    while (true) {
      int sig = 0;
      if (sigwait(&set, &sig) != 0) continue;
      if (stopping_) return;
      on_signal_(sig);
    }
  });
}

ShutdownSignals::~ShutdownSignals() {
  stopping_ = true;
  // Wakes sigwait() on that thread alone; the process-wide mask still blocks the signal.
  pthread_kill(thread_.native_handle(), SIGTERM);
  thread_.join();
}
