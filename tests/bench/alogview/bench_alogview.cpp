// alogview on a big log: the Alpha fixture tiled to 1 GB (TiledAlog), opened as alogview
// opens it. Prints key=value lines:
//   open_s            opening (header, first block, the file's last time from its tail)
//   first_frame_s     open + the scene at the start + an OSMesa frame: what the page shows first
//   index_s           indexing the whole file (the page does this behind its first frame)
//   seek_end_s        the scene rebuilt at the end after indexing (a slider jump)
//   seek_mid_s        the same in the middle
//   png_end_process_s `alogview big.alog --png=... --time=<end>` as a process, wall time
//   png_start_process_s the same at 10 s: a process's time to its first frame
//   max_rss_mb        the benchmark's peak memory with the whole file indexed
//
// usage: bench_alogview [size_in_MB]   (MOOSIVP_BIN and MOOSIVP_SHARED as for the tests)
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "AlogView.h"
#include "TiledAlog.h"

namespace fs = std::filesystem;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void print(const std::string& key, double value) { std::printf("%s=%.3f\n", key.c_str(), value); }

double runProcess(const std::string& cmd) {
  const double t0 = now();
  if (std::system(cmd.c_str()) != 0) std::cerr << "failed: " << cmd << "\n";
  return now() - t0;
}

}  // namespace

int main(int argc, char** argv) {
  const uintmax_t megabytes = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1024;
  const char* bin = std::getenv("MOOSIVP_BIN");
  const char* shared = std::getenv("MOOSIVP_SHARED");
  if (!bin || !shared) {
    std::cerr << "bench_alogview: set MOOSIVP_BIN and MOOSIVP_SHARED\n";
    return 1;
  }
  const fs::path source = fs::path(shared) / "fixtures/logs/alpha_warp10/alpha_warp10.alog";
  const fs::path dir = fs::temp_directory_path() / ("bench_alogview_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path log = dir / "big.alog";
  const double span = writeTiledAlog(source, log, megabytes * 1024 * 1024);
  const double gb = static_cast<double>(fs::file_size(log)) / (1024.0 * 1024 * 1024);
  std::system(("cat '" + log.string() + "' > /dev/null").c_str());  // warm the page cache

  AlogViewOptions o;
  o.files = {log.string()};
  o.width = 800, o.height = 600;
  AlogView view(o);
  std::string why;
  std::ostringstream notes;
  const double t0 = now();
  if (!view.open(why, notes)) {
    std::cerr << why << "\n";
    return 1;
  }
  const double t_open = now();
  const Image first = view.frame(view.startTime(), 800, 600);
  const double t_first = now();
  while (view.logs().indexSome()) {
  }
  const double t_index = now();
  view.seek(view.endTime());
  const double t_end = now();
  view.seek(view.startTime() + span / 2);
  const double t_mid = now();

  struct rusage usage {};
  getrusage(RUSAGE_SELF, &usage);
  const std::string alv = "'" + std::string(bin) + "/alogview' '" + log.string() + "'";
  const double png_end = runProcess(alv + " --png='" + (dir / "end.png").string() +
                                    "' --time=" + std::to_string(span - 1) + " --geometry=800x600");
  const double png_start = runProcess(alv + " --png='" + (dir / "start.png").string() +
                                      "' --time=10 --geometry=800x600");

  print("file_gb", gb);
  print("mission_span_s", span);
  print("open_s", t_open - t0);
  print("first_frame_s", t_first - t0);
  print("first_frame_empty", first.empty() ? 1 : 0);
  print("index_s", t_index - t_first);
  print("index_s_per_gb", (t_index - t_first) / gb);
  print("seek_end_s", t_end - t_index);
  print("seek_mid_s", t_mid - t_end);
  print("scene_lines_fed_total", static_cast<double>(view.replay().linesFed()));
  print("png_end_process_s", png_end);
  print("png_start_process_s", png_start);
  print("max_rss_mb", usage.ru_maxrss / 1024.0);
  fs::remove_all(dir);
  return 0;
}
