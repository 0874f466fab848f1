// Lock-step round trip (docs/lockstep.md): how many rounds per second a lock-step MOOSDB and
// N of our apps (pEchoVar at the driver's period, so all tick in every round) turn over, the
// driver (LockStepDriver) answering each tick at once. One round is the whole chain: the DB
// grants the ticks, each app's comms thread reads its tick and wakes the app thread, the app
// iterates and answers, the DB applies the round's posts. Prints key=value lines:
//   lockstep_rounds_bench [--rounds=N] [--apps=N] [--quick]   (--apps: that case only)
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "LiveMission.h"
#include "LockStepDriver.h"
#include "MBUtils.h"
#include "MOOSDBProcess.h"
#include "TestProcess.h"

using namespace moos::test;
using Clock = std::chrono::steady_clock;

namespace {

// Rounds per second with `apps` pEchoVars; -1 if the clock did not run.
double roundsPerSecond(int apps, int rounds) {
  std::string names = "driver";
  for (int i = 0; i < apps; ++i) names += ", echo" + std::to_string(i);
  MOOSDBProcess db({}, "LockStep = true\nLockStepWaitFor = " + names + "\n");
  std::string blocks = "LockStep = true\n";
  for (int i = 0; i < apps; ++i)
    blocks += "ProcessConfig = echo" + std::to_string(i) +
              "\n{\n  AppTick = 10\n  echo = PING -> PONG" + std::to_string(i) + "\n}\n";
  LiveMission mission(db, 1, blocks);
  std::vector<std::unique_ptr<TestProcess>> procs;
  for (int i = 0; i < apps; ++i)
    procs.push_back(std::make_unique<TestProcess>(
        "pEchoVar", std::vector<std::string>{mission.path, "--alias=echo" + std::to_string(i)}));
  LockStepDriver driver(db.port(), "driver", 0.1, {});
  if (!driver.nextTick(20)) return -1;
  const auto start = Clock::now();
  for (int r = 0; r < rounds; ++r) {
    driver.post("PING", r);
    driver.done();
    if (!driver.nextTick(20)) return -1;
  }
  return rounds / std::chrono::duration<double>(Clock::now() - start).count();
}

// The same with a second wire participant in place of the apps: the DB's share of a round.
double roundsPerSecondTwoDrivers(int rounds) {
  MOOSDBProcess db({}, "LockStep = true\nLockStepWaitFor = driver, other\n");
  std::atomic<bool> failed{false};
  std::thread other([&] {
    LockStepDriver d(db.port(), "other", 0.1, {});
    for (int r = 0; r <= rounds; ++r) {
      if (!d.nextTick(20)) {
        failed = true;
        return;
      }
      d.done();
    }
  });
  LockStepDriver driver(db.port(), "driver", 0.1, {});
  double rps = -1;
  if (driver.nextTick(20)) {
    const auto start = Clock::now();
    int r = 0;
    for (; r < rounds; ++r) {
      driver.done();
      if (!driver.nextTick(20)) break;
    }
    if (r == rounds) rps = rounds / std::chrono::duration<double>(Clock::now() - start).count();
    driver.done();
  }
  other.join();
  return failed ? -1 : rps;
}

}  // namespace

int main(int argc, char** argv) {
  int rounds = 3000;
  std::vector<int> cases{0, 1, 4};
  bool drivers = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") rounds = 200;
    if (strBegins(a, "--rounds=")) rounds = std::atoi(a.c_str() + 9);
    if (strBegins(a, "--apps=")) {
      cases = {std::atoi(a.c_str() + 7)};
      drivers = false;
    }
  }
  bool ok = true;
  if (drivers) {
    const double two = roundsPerSecondTwoDrivers(rounds);
    std::printf("lockstep_round_us_two_drivers=%.1f\n", two > 0 ? 1e6 / two : -1);
    ok = two > 0;
  }
  for (int apps : cases) {
    const double rps = roundsPerSecond(apps, rounds);
    ok = ok && rps > 0;
    std::printf("lockstep_rounds_per_s_apps%d=%.1f\nlockstep_round_us_apps%d=%.1f\n", apps, rps,
                apps, rps > 0 ? 1e6 / rps : -1);
    std::fflush(stdout);
  }
  return ok ? 0 : 1;
}
