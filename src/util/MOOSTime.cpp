#include "MOOSTime.h"

#include <atomic>
#include <chrono>
#include <thread>

namespace {
std::atomic<double> g_warp{1.0};
std::atomic<double> g_skew{0.0};
std::atomic<bool> g_lockstep{false};
std::atomic<double> g_step_time{0.0};
}  // namespace

double MOOSRealTime() {
  using namespace std::chrono;
  return duration<double>(system_clock::now().time_since_epoch()).count();
}

double MOOSLocalTime() {
  if (g_lockstep.load(std::memory_order_relaxed))
    return g_step_time.load(std::memory_order_relaxed);
  return MOOSRealTime() * g_warp.load(std::memory_order_relaxed);
}

double MOOSTime() {
  if (g_lockstep.load(std::memory_order_relaxed))
    return g_step_time.load(std::memory_order_relaxed);
  return MOOSRealTime() * g_warp.load(std::memory_order_relaxed) +
         g_skew.load(std::memory_order_relaxed);
}

void SetMOOSTimeWarp(double warp) {
  if (warp > 0) g_warp.store(warp);
}
double GetMOOSTimeWarp() { return g_warp.load(std::memory_order_relaxed); }
void SetMOOSSkew(double skew) { g_skew.store(skew); }
double GetMOOSSkew() { return g_skew.load(std::memory_order_relaxed); }

void MOOSPause(int ms, bool warped) {
  double real_ms = warped ? ms / GetMOOSTimeWarp() : ms;
  std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(real_ms));
}

void SetMOOSLockStep(bool on, double start) {
  if (on) g_step_time.store(start);
  g_lockstep.store(on);
}

bool IsMOOSLockStep() { return g_lockstep.load(std::memory_order_relaxed); }

void SetMOOSLockStepTime(double t) { g_step_time.store(t); }

double MOOSPacingTime() { return IsMOOSLockStep() ? MOOSTime() : MOOSRealTime(); }

double MOOSStopwatchTime() {
  if (IsMOOSLockStep()) return 0;
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}
