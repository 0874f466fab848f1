// Throughput of aloggrep, alogscan and alogclip on a generated 1 GB log, against the
// practical limit of reading the file (grep -F | wc -l) in the same run. The log is the
// Alpha fixture mission repeated end to end with shifted times, so it has a real mission's
// mix of lines and one long, ordered time line. Prints one key=value line per figure.
//
// usage: bench_alog [size_in_MB]   (MOOSIVP_BIN and MOOSIVP_SHARED as for the tests)
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "TiledAlog.h"

namespace fs = std::filesystem;

namespace {

struct Run {
  double seconds = 0;
  long max_rss_kb = 0;
};

// Runs `cmd` under /bin/sh, timing it and reading its peak memory from wait4().
Run runShell(const std::string& cmd) {
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  struct rusage usage {};
  wait4(pid, &status, 0, &usage);
  Run r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.max_rss_kb = usage.ru_maxrss;
  return r;
}

// Best of three runs: the figure least disturbed by the rest of the machine.
Run best(const std::string& cmd) {
  Run b = runShell(cmd);
  for (int i = 0; i < 2; ++i) {
    const Run r = runShell(cmd);
    if (r.seconds < b.seconds) b = r;
  }
  return b;
}

void print(const std::string& key, double value) { std::printf("%s=%.3f\n", key.c_str(), value); }

}  // namespace

int main(int argc, char** argv) {
  const uintmax_t megabytes = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1024;
  const char* bin_env = std::getenv("MOOSIVP_BIN");
  const char* shared_env = std::getenv("MOOSIVP_SHARED");
  if (!bin_env || !shared_env) {
    std::cerr << "bench_alog: set MOOSIVP_BIN and MOOSIVP_SHARED\n";
    return 1;
  }
  const std::string bin = bin_env;
  const fs::path source = fs::path(shared_env) / "fixtures/logs/alpha_warp10/alpha_warp10.alog";
  const fs::path dir = fs::temp_directory_path() / ("bench_alog_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path log = dir / "big.alog";
  const double span = writeTiledAlog(source, log, megabytes * 1024 * 1024);
  const double gb = static_cast<double>(fs::file_size(log)) / (1024.0 * 1024 * 1024);
  const std::string f = "'" + log.string() + "'";
  runShell("cat " + f + " > /dev/null");  // warm the page cache

  const Run grep = best("grep -F -e NAV_X -e NAV_Y " + f + " | wc -l > /dev/null");
  const Run agrep =
      best("'" + bin + "/aloggrep' " + f + " NAV_X NAV_Y --no_report | wc -l > /dev/null");
  const Run scan = best("'" + bin + "/alogscan' " + f + " -n > /dev/null");
  const std::string lo = std::to_string(span * 0.45), hi = std::to_string(span * 0.55);
  const Run clip = best("'" + bin + "/alogclip' " + f + " " + lo + " " + hi + " > /dev/null");
  // The same grep on a gzip copy (what pLogger's CompressAlogs leaves): decompression on top.
  const std::string gz = "'" + log.string() + ".gz'";
  runShell("gzip -1 -c " + f + " > " + gz);
  const Run agrep_gz =
      best("'" + bin + "/aloggrep' " + gz + " NAV_X NAV_Y --no_report | wc -l > /dev/null");

  print("file_gb", gb);
  print("grep_f_s_per_gb", grep.seconds / gb);
  print("aloggrep_s_per_gb", agrep.seconds / gb);
  print("alogscan_s_per_gb", scan.seconds / gb);
  print("alogclip_s_per_gb", clip.seconds / gb);
  print("aloggrep_gz_s_per_gb", agrep_gz.seconds / gb);
  print("aloggrep_vs_grep_f", agrep.seconds / grep.seconds);
  print("alogscan_vs_grep_f", scan.seconds / grep.seconds);
  print("alogclip_vs_grep_f", clip.seconds / grep.seconds);
  print("aloggrep_max_rss_mb", agrep.max_rss_kb / 1024.0);
  print("alogscan_max_rss_mb", scan.max_rss_kb / 1024.0);
  print("alogclip_max_rss_mb", clip.max_rss_kb / 1024.0);
  print("aloggrep_gz_max_rss_mb", agrep_gz.max_rss_kb / 1024.0);
  fs::remove_all(dir);
  return 0;
}
