#include <signal.h>

#include <boost/test/unit_test.hpp>
#include <map>

#include "RunStopper.h"

namespace {

// Simulated processes: each dies on some signal; a pAntler takes its apps with it.
struct World {
  struct Sim {
    bool alive = true;
    int dies_on = SIGTERM;
    std::vector<pid_t> children;
  };
  std::map<pid_t, Sim> procs;
  std::vector<std::pair<pid_t, int>> sent;
  double clock = 0;

  StopHooks hooks() {
    StopHooks h;
    h.signal = [this](pid_t pid, int sig) {
      sent.emplace_back(pid, sig);
      Sim& s = procs[pid];
      if (sig == s.dies_on || sig == SIGKILL) {
        s.alive = false;
        for (pid_t c : s.children) procs[c].alive = false;
      }
    };
    h.alive = [this](pid_t pid) { return procs[pid].alive; };
    h.pause = [this](double s) { clock += s; };
    h.now = [this] { return clock; };
    return h;
  }
};

ProcessInfo target(pid_t pid, const std::string& program) {
  ProcessInfo p;
  p.pid = pid;
  p.exe = "/bin/" + program;
  return p;
}

}  // namespace

BOOST_AUTO_TEST_CASE(pantler_first_then_what_is_left) {
  World w;
  w.procs[10] = {true, SIGTERM, {11, 12}};
  w.procs[11] = {};
  w.procs[12] = {};
  w.procs[20] = {};  // a uMAC of the run, no pAntler's child
  const auto left = stopRuns(
      {target(11, "MOOSDB"), target(12, "pHelmIvP"), target(10, "pAntler"), target(20, "uMAC")}, 10,
      w.hooks());
  BOOST_TEST(left.empty());
  // The pAntler alone is signalled first; its apps went with it; then only the uMAC.
  BOOST_TEST((w.sent == std::vector<std::pair<pid_t, int>>{{10, SIGTERM}, {20, SIGTERM}}));
}

BOOST_AUTO_TEST_CASE(a_process_deaf_to_sigterm_gets_sigkill_after_the_grace) {
  World w;
  w.procs[30] = {true, SIGKILL, {}};
  const auto left = stopRuns({target(30, "pStubborn")}, 2.5, w.hooks());
  BOOST_TEST(left.empty());
  BOOST_TEST((w.sent == std::vector<std::pair<pid_t, int>>{{30, SIGTERM}, {30, SIGKILL}}));
  BOOST_TEST(w.clock >= 2.5);
  BOOST_TEST(w.clock < 3.0);
}

BOOST_AUTO_TEST_CASE(what_even_sigkill_does_not_stop_is_reported) {
  World w;
  w.procs[40] = {true, 0, {}};
  StopHooks h = w.hooks();
  h.signal = [&](pid_t pid, int sig) { w.sent.emplace_back(pid, sig); };  // nothing dies
  BOOST_TEST(stopRuns({target(40, "pStuck")}, 1, h) == std::vector<pid_t>{40});
}
