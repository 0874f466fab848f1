#include "RunStopper.h"

#include <signal.h>

#include <chrono>
#include <thread>

#include "MissionRun.h"

namespace {

constexpr double kLookInterval = 0.05;

std::vector<pid_t> living(const std::vector<pid_t>& pids, const StopHooks& h) {
  std::vector<pid_t> out;
  for (pid_t p : pids)
    if (h.alive(p)) out.push_back(p);
  return out;
}

// SIGTERM, then up to `grace` seconds for them to go, then SIGKILL for the rest.
void wave(const std::vector<pid_t>& pids, double grace, const StopHooks& h) {
  std::vector<pid_t> left = living(pids, h);
  for (pid_t p : left) h.signal(p, SIGTERM);
  const double end = h.now() + grace;
  while (!(left = living(left, h)).empty() && h.now() < end) h.pause(kLookInterval);
  for (pid_t p : left) h.signal(p, SIGKILL);
  const double reap_end = h.now() + 1;
  while (!(left = living(left, h)).empty() && h.now() < reap_end) h.pause(kLookInterval);
}

}  // namespace

StopHooks systemStopHooks() {
  StopHooks h;
  h.signal = [](pid_t pid, int sig) { ::kill(pid, sig); };
  h.alive = [](pid_t pid) {
    ProcessInfo info;
    return ::kill(pid, 0) == 0 && readProcess("/proc", pid, info) && info.state != 'Z';
  };
  h.pause = [](double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); };
  h.now = [] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  };
  return h;
}

std::vector<pid_t> stopRuns(const std::vector<ProcessInfo>& targets, double grace,
                            const StopHooks& hooks) {
  std::vector<pid_t> antlers, all;
  for (const ProcessInfo& p : targets) {
    all.push_back(p.pid);
    if (programName(p) == "pAntler") antlers.push_back(p.pid);
  }
  if (!antlers.empty()) wave(antlers, grace, hooks);
  wave(all, grace, hooks);
  return living(all, hooks);
}
