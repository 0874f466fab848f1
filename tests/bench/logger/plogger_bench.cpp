// pLogger throughput: a MOOSDB, pLogger logging two variables, and one publisher sending a
// paced stream (100,000 messages/s by default) for a while; then SIGTERM and a count of the
// .alog. Prints key=value lines:
//   plogger_bench [--rate=N] [--seconds=S] [--quick]     (--quick: 3 s, for CTest)
// A rate of 0 sends flat out and reports what pLogger sustained.
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "MOOSDBProcess.h"
#include "TestProcess.h"
#include "WireTestClient.h"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// User plus system CPU seconds of a process, from /proc.
double cpuSeconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t close = stat.rfind(')');
  if (close == std::string::npos) return -1;
  std::istringstream rest(stat.substr(close + 2));
  std::string field;
  unsigned long long utime = 0, stime = 0;
  for (int i = 3; i <= 15 && rest >> field; ++i) {
    if (i == 14) utime = std::stoull(field);
    if (i == 15) stime = std::stoull(field);
  }
  return static_cast<double>(utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

// Lines of the .alog that log `var` (the variable column starts at 17).
size_t countEntries(const fs::path& alog, const std::string& var) {
  std::ifstream in(alog);
  const std::string needle = " " + var + " ";
  size_t n = 0;
  for (std::string line; std::getline(in, line);)
    if (line.compare(16, needle.size() - 1, needle.substr(1)) == 0) ++n;
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  double rate = 100000, duration = 60;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a.rfind("--rate=", 0) == 0)
      rate = std::atof(a.c_str() + 7);
    else if (a.rfind("--seconds=", 0) == 0)
      duration = std::atof(a.c_str() + 10);
    else if (a == "--quick")
      duration = 3;
    else {
      std::cerr << "usage: plogger_bench [--rate=N] [--seconds=S] [--quick]\n";
      return 2;
    }
  }
  std::string tmpl = (fs::temp_directory_path() / "plogger_bench_XXXXXX").string();
  const fs::path dir = ::mkdtemp(tmpl.data());
  int rc = 0;
  try {
    moos::test::MOOSDBProcess db;
    const fs::path mission = dir / "bench.moos";
    std::ofstream(mission) << "ServerPort = " << db.port() << "\nProcessConfig = pLogger\n{\n"
                           << "  AppTick = 5\n  File = BENCH\n  FileTimeStamp = false\n"
                           << "  PATH = " << dir.string()
                           << "\n  LoggingDirectorySummaryFile = " << (dir / "last").string()
                           << "\n  Log = BENCH_D @ 0\n"
                           << "  Log = BENCH_S @ 0\n  Log = READY @ 0\n}\n";
    moos::test::TestProcess logger("pLogger", {mission.string()});
    moos::test::WireTestClient pub(db.port());
    pub.handshake("bench_pub");
    const fs::path alog = dir / "BENCH" / "BENCH.alog";
    // Ready when a probe has made it to the file.
    for (int i = 0; i < 200 && countEntries(alog, "READY") == 0; ++i) {
      pub.notify("READY", 1.0);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }

    // Packets of 1 ms worth of messages, sent on a fixed schedule so the rate holds even if
    // one packet is late; at rate 0 packets of 500 go out back to back.
    const size_t per_packet =
        rate > 0 ? std::max<size_t>(1, static_cast<size_t>(rate / 1000)) : 500;
    const auto period = rate > 0 ? std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(per_packet / rate))
                                 : Clock::duration(0);
    size_t sent_d = 0, sent_s = 0;
    const double cpu_before = cpuSeconds(logger.pid());
    const auto start = Clock::now();
    auto next = start;
    std::vector<CMOOSMsg> packet;
    while (seconds(Clock::now() - start) < duration) {
      packet.clear();
      for (size_t i = 0; i < per_packet; ++i) {
        if ((sent_d + sent_s) % 4 == 3) {
          packet.push_back(pub.makeNotify("BENCH_S", "status=ok,seq=" + std::to_string(sent_s)));
          ++sent_s;
        } else {
          packet.push_back(pub.makeNotify("BENCH_D", static_cast<double>(sent_d) * 0.001));
          ++sent_d;
        }
      }
      pub.send(packet);
      if (rate > 0) {
        next += period;
        std::this_thread::sleep_until(next);
      }
    }
    const double send_time = seconds(Clock::now() - start);
    pub.serverRequest("VAR_SUMMARY");  // the DB has taken everything once this is answered
    pub.collect([](const CMOOSMsg& m) { return m.GetKey() == "VAR_SUMMARY"; }, 60);
    const double cpu = cpuSeconds(logger.pid()) - cpu_before;
    const auto stop_start = Clock::now();
    const int status = logger.stop(SIGTERM, 30);
    const double stop_time = seconds(Clock::now() - stop_start);

    const size_t logged_d = countEntries(alog, "BENCH_D");
    const size_t logged_s = countEntries(alog, "BENCH_S");
    const size_t sent = sent_d + sent_s, logged = logged_d + logged_s;
    const std::string tag = rate > 0 ? "plogger_" + std::to_string(static_cast<long>(rate))
                                     : std::string("plogger_flat_out");
    std::printf("%s_sent=%zu\n", tag.c_str(), sent);
    std::printf("%s_logged=%zu\n", tag.c_str(), logged);
    std::printf("%s_lost=%zu\n", tag.c_str(), sent - std::min(sent, logged));
    std::printf("%s_seconds=%.2f\n", tag.c_str(), send_time);
    std::printf("%s_msgs_per_s=%.0f\n", tag.c_str(), logged / send_time);
    // Until pLogger had written the last message and exited: what it really sustained.
    const double end_to_end = seconds(Clock::now() - start);
    std::printf("%s_end_to_end_msgs_per_s=%.0f\n", tag.c_str(), logged / end_to_end);
    std::printf("%s_cpu_percent=%.1f\n", tag.c_str(), 100.0 * cpu / send_time);
    std::printf("%s_alog_mb=%.1f\n", tag.c_str(), fs::file_size(alog) / 1e6);
    std::printf("%s_shutdown_s=%.2f\n", tag.c_str(), stop_time);
    std::printf("%s_exit_code=%d\n", tag.c_str(), WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    if (logged != sent || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      // Say why: pLogger's and the DB's own words (a cut-off names the queue bound).
      std::cerr << "pLogger stderr:\n"
                << logger.errorOutput() << "MOOSDB output:\n"
                << db.process().output() << db.process().errorOutput();
      rc = 1;
    }
  } catch (const std::exception& e) {
    std::cerr << "plogger_bench: " << e.what() << "\n";
    rc = 1;
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  return rc;
}
