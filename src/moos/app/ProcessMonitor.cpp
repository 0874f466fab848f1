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

ProcessMemory readProcessMemory(const std::string& status_path) {
  ProcessMemory m;
  std::ifstream status(status_path);
  std::string line;
  while (std::getline(status, line)) {
    std::istringstream in(line);
    std::string key;
    long kb = -1;
    in >> key >> kb;
    if (key == "VmRSS:") m.rss_kb = kb;
    if (key == "VmHWM:") m.peak_kb = kb;
  }
  return m;
}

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

  const ProcessMemory m = readProcessMemory("/proc/self/status");
  s.memory_kb = m.rss_kb;
  s.memory_max_kb = m.peak_kb;
  return s;
}
