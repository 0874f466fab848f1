// Stopping the processes of the runs, gently first: the pAntlers get SIGTERM (each stops
// the apps it launched, with its own grace period), then whatever is still alive gets
// SIGTERM; each wave is given `grace` seconds, then SIGKILL. The system calls come through
// hooks so the order and timing are unit-tested without real processes.
#pragma once

#include <sys/types.h>

#include <functional>
#include <vector>

#include "ProcessTable.h"

struct StopHooks {
  std::function<void(pid_t, int)> signal;
  std::function<bool(pid_t)> alive;   // false once it has exited (a zombie has exited)
  std::function<void(double)> pause;  // seconds between looks
  std::function<double()> now;        // seconds, monotonic
};

StopHooks systemStopHooks();

// Returns the processes still alive at the end (none, unless even SIGKILL failed).
std::vector<pid_t> stopRuns(const std::vector<ProcessInfo>& targets, double grace,
                            const StopHooks& hooks);
