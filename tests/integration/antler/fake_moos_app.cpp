// Stands in for a MOOS app in pAntler's tests until the real apps exist: writes its
// argument vector and process group to $ANTLER_TEST_OUT/<pid>.argv, then waits for
// SIGTERM (and notes it in <pid>.term).
//   --ignore-term    ignore SIGTERM, so only SIGKILL ends it
//   --exit-after=S   exit by itself after S seconds, with status 3
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

namespace {

volatile sig_atomic_t g_terminated = 0;

void onTerm(int) { g_terminated = 1; }

}  // namespace

int main(int argc, char** argv) {
  const char* out = std::getenv("ANTLER_TEST_OUT");
  if (!out) return 2;
  bool ignore_term = false;
  double exit_after = -1;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--ignore-term") ignore_term = true;
    if (a.rfind("--exit-after=", 0) == 0) exit_after = std::atof(a.c_str() + 13);
  }
  signal(SIGTERM, ignore_term ? SIG_IGN : onTerm);

  std::string base = std::string(out) + "/" + std::to_string(getpid());
  {
    // Written under a temporary name and renamed, so a reader never sees half a file.
    std::ofstream f(base + ".tmp");
    f << "pgid=" << getpgrp() << "\n";
    for (int i = 0; i < argc; ++i) f << argv[i] << "\n";
  }
  std::rename((base + ".tmp").c_str(), (base + ".argv").c_str());

  auto start = std::chrono::steady_clock::now();
  while (!g_terminated) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (exit_after >= 0 &&
        std::chrono::steady_clock::now() - start > std::chrono::duration<double>(exit_after))
      return 3;
  }
  std::ofstream(base + ".term") << "SIGTERM\n";
  return 0;
}
