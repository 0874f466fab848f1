#include "MOOSTime.h"

#include <atomic>
#include <chrono>
#include <thread>

namespace {
std::atomic<double> g_warp{1.0};
std::atomic<double> g_skew{0.0};
}  // namespace

double MOOSRealTime() {
  using namespace std::chrono;
  return duration<double>(system_clock::now().time_since_epoch()).count();
}

double MOOSLocalTime() { return MOOSRealTime() * g_warp.load(std::memory_order_relaxed); }
double MOOSTime() { return MOOSLocalTime() + g_skew.load(std::memory_order_relaxed); }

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
