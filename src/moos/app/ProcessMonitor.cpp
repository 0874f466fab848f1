#include "ProcessMonitor.h"

#include <sys/resource.h>

#include <fstream>
#include <sstream>
#include <string>

namespace {

double processCpuSeconds() {
  rusage u{};
  if (getrusage(RUSAGE_SELF, &u) != 0) return -1;
  return u.ru_utime.tv_sec + u.ru_utime.tv_usec / 1e6 + u.ru_stime.tv_sec +
         u.ru_stime.tv_usec / 1e6;
}

}  // namespace

ProcessMonitor::Sample ProcessMonitor::sample() {
  Sample s;
  auto now = std::chrono::steady_clock::now();
  double cpu = processCpuSeconds();
  if (last_cpu_s_ >= 0 && cpu >= 0) {
    double wall = std::chrono::duration<double>(now - last_wall_).count();
    if (wall > 0) s.cpu_percent = 100.0 * (cpu - last_cpu_s_) / wall;
  }
  last_cpu_s_ = cpu;
  last_wall_ = now;

  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    std::istringstream in(line);
    std::string key;
    long kb = -1;
    in >> key >> kb;
    if (key == "VmRSS:") s.memory_kb = kb;
    if (key == "VmHWM:") s.memory_max_kb = kb;
  }
  return s;
}
