#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <chrono>
#include <string>

#include "BehaviorTestHelm.h"

// Kilo's configuration (Listing 20.3) with a short hang: idle until deployed, then its
// duration counts only while it runs; when it runs out the iteration takes the hang's
// seconds of wall clock, and the behavior dies.
BOOST_AUTO_TEST_CASE(test_failure_hangs_when_its_duration_runs_out) {
  CleanHelm h(
      "Behavior = BHV_TestFailure\n{\n name = test_failure\n condition = DEPLOY=true\n"
      " duration = 3\n duration_idle_decay = false\n failure_type = hang,0.3\n}\n");
  for (int i = 0; i < 5; ++i) h.step();  // idle: no countdown
  h.mail("DEPLOY", "true");
  auto slowest = std::chrono::duration<double>::zero();
  double died_at = -1;
  for (int i = 0; i < 6 && died_at < 0; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const auto r = h.step();
    const auto took = std::chrono::steady_clock::now() - start;
    if (took > slowest) slowest = took;
    if (lastPost(r, "IVPHELM_LIFE_EVENT").find("event=death") != std::string::npos)
      died_at = h.now();
  }
  BOOST_CHECK_EQUAL(died_at, 9);  // ran at 6, 7, 8: 3 s at 9
  BOOST_CHECK_GE(slowest.count(), 0.3);
  BOOST_CHECK(h.engine().getBehaviorNames().empty());
}

// failure_type = crash takes the whole helm down (SIGABRT), as the original's assert(0).
BOOST_AUTO_TEST_CASE(test_failure_crash_aborts_the_helm) {
  const pid_t child = fork();
  BOOST_REQUIRE(child >= 0);
  if (child == 0) {
    const rlimit no_core{0, 0};
    setrlimit(RLIMIT_CORE, &no_core);  // the abort is expected: leave no core file
    signal(SIGABRT, SIG_DFL);          // and the test framework's handler is not for it
    PluginHelm h("Behavior = BHV_TestFailure\n{\n duration = 0\n}\n");
    for (int i = 0; i < 3; ++i) h.step();
    _exit(0);  // not reached when it works
  }
  int status = 0;
  BOOST_REQUIRE_EQUAL(waitpid(child, &status, 0), child);
  BOOST_CHECK(WIFSIGNALED(status) && WTERMSIG(status) == SIGABRT);
}

BOOST_AUTO_TEST_CASE(test_failure_types) {
  // Kilo's own spelling, burn,3, is the hang.
  CleanHelm kilo("Behavior = BHV_TestFailure\n{\n failure_type = burn,3\n}\n");
  PluginHelm bad("Behavior = BHV_TestFailure\n{\n failure_type = explode\n}\n");
  BOOST_REQUIRE_EQUAL(bad.problems().size(), 1u);
  BOOST_CHECK_EQUAL(bad.problems()[0],
                    "test.bhv: Line 3: failure_type = explode (expected crash, hang[,secs] or "
                    "burn[,secs])");
  PluginHelm bad_secs("Behavior = BHV_TestFailure\n{\n failure_type = hang,soon\n}\n");
  BOOST_REQUIRE_EQUAL(bad_secs.problems().size(), 1u);
}
