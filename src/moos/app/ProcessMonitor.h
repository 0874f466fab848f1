// What an app reports about its own process in <APPNAME>_STATUS: CPU load since the last
// sample and resident memory, read from the kernel (getrusage, /proc/self/status).
#pragma once

#include <chrono>
#include <string>

// Resident and peak resident memory in kB from a /proc/<pid>/status file (-1 where it cannot
// be read): an app's own status, and uMemWatch's view of other processes.
struct ProcessMemory {
  long rss_kb = -1;
  long peak_kb = -1;
};
ProcessMemory readProcessMemory(const std::string& status_path);

class ProcessMonitor {
 public:
  struct Sample {
    double cpu_percent = -1;  // -1 when unknown (first sample)
    long memory_kb = -1;      // resident set size; -1 when unreadable
    long memory_max_kb = -1;  // peak resident set size
  };
  Sample sample();

 private:
  double last_cpu_s_ = -1;
  std::chrono::steady_clock::time_point last_wall_;
};
