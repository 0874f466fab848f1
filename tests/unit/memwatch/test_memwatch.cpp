// uMemWatch (inferred from the original's s5_echo and m2_berta missions and logs): which
// apps are watched, <APP>_PID subscriptions from DB_CLIENTS, <APP>_MEM every gap, and the
// app through InProcessComms with a stand-in memory reader; /proc read for this process.
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <chrono>
#include <map>

#include "AppUnitTest.h"
#include "InProcessComms.h"
#include "MemWatch.h"
#include "MissionFile.h"
#include "UMemWatch.h"

using moos::test::contains;

namespace {
// pid -> kB; a pid not in the map has no process.
struct FakeProcs {
  std::map<long, long> kb;
  MemWatch::Reader reader() {
    return [this](long pid) {
      ProcessMemory m;
      if (auto it = kb.find(pid); it != kb.end()) m.rss_kb = it->second;
      return m;
    };
  }
};
}  // namespace

BOOST_AUTO_TEST_CASE(watch_only_and_ignore_decide_which_apps_are_watched) {
  FakeProcs procs;
  MemWatch all(procs.reader());
  BOOST_TEST(all.watched("pHelmIvP"));
  MemWatch some(procs.reader());
  some.addWatchOnly("pHelmIvP");
  some.addWatchOnly("pMarineViewer");  // s5_echo's watch_only
  some.addIgnore("pMarineViewer");
  BOOST_TEST(some.watched("PHELMIVP"));
  BOOST_TEST(!some.watched("pMarineViewer"));
  BOOST_TEST(!some.watched("pNodeReporter"));
}

// As the original's DB_RWSUMMARY shows: one <APP>_PID subscription per client, once.
BOOST_AUTO_TEST_CASE(every_client_gets_its_pid_variable_subscribed_once) {
  FakeProcs procs;
  MemWatch w(procs.reader());
  BOOST_TEST(w.onClients("uMemWatch,pHelmIvP,") ==
             (std::vector<std::string>{"UMEMWATCH_PID", "PHELMIVP_PID"}));
  BOOST_TEST(w.onClients("pHelmIvP,pNodeReporter,") ==
             std::vector<std::string>{"PNODEREPORTER_PID"});
}

BOOST_AUTO_TEST_CASE(memory_is_posted_per_gap_with_its_change) {
  FakeProcs procs;
  procs.kb = {{100, 5000}, {200, 800}};
  MemWatch w(procs.reader());
  w.setGap(2);
  w.addWatchOnly("pHelmIvP");
  w.onPid("pHelmIvP", 100);
  w.onPid("pNodeReporter", 200);  // not watched
  auto posts = w.sample(10);
  BOOST_REQUIRE_EQUAL(posts.size(), 1u);
  BOOST_TEST(posts[0].var == "PHELMIVP_MEM");
  BOOST_TEST(posts[0].kb == 5000.0);
  procs.kb[100] = 5200;
  BOOST_TEST(w.sample(11).empty());  // within the gap
  BOOST_REQUIRE_EQUAL(w.sample(12).size(), 1u);
  BOOST_TEST(w.apps()[0].delta_kb == 200);
  procs.kb.erase(100);  // the helm exited
  BOOST_TEST(w.sample(14).empty());
  BOOST_TEST(w.apps()[0].gone);
  w.onPid("pHelmIvP", 300);  // restarted: a new pid, a fresh record
  BOOST_TEST(w.apps()[0].pid == 300);
  BOOST_TEST(!w.apps()[0].gone);
}

BOOST_AUTO_TEST_CASE(this_process_memory_is_read_from_proc) {
  const ProcessMemory m = UMemWatch::procStatusReader(::getpid());
  BOOST_TEST(m.rss_kb > 0);
  BOOST_TEST(m.peak_kb >= m.rss_kb);
  BOOST_TEST(UMemWatch::procStatusReader(-5).rss_kb == -1);
}

// m2_berta's block (watch_only = pHelmIvP), the gap shortened so the test need not wait.
BOOST_AUTO_TEST_CASE(app_subscribes_pids_and_posts_memory) {
  FakeProcs procs;
  procs.kb = {{4242, 12345}, {4343, 999}};
  UMemWatch app(procs.reader());
  InProcessComms comms("uMemWatch", "abe");
  BOOST_REQUIRE(app.StartUp(
      "uMemWatch",
      MissionFile::fromString(moos::test::blockMission("uMemWatch",
                                                       "  AppTick   = 0.4\n  CommsTick = 0.4\n"
                                                       "  absolute_time_gap = 0.05\n"
                                                       "  watch_only = pHelmIvP\n"),
                              "m.moos"),
      comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, moos::test::appcastText(app));
  comms.Connect();
  BOOST_TEST(comms.Subscriptions().has("DB_CLIENTS"));
  comms.Deliver("DB_CLIENTS", "uMemWatch,pHelmIvP,pNodeReporter,", "MOOSDB_abe");
  app.Step();
  BOOST_TEST(comms.Subscriptions().has("PHELMIVP_PID"));
  BOOST_TEST(comms.Subscriptions().has("PNODEREPORTER_PID"));
  comms.Deliver("PHELMIVP_PID", 4242.0, "pHelmIvP");
  comms.Deliver("PNODEREPORTER_PID", 4343.0, "pNodeReporter");
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (comms.PostedTo("PHELMIVP_MEM").empty() && std::chrono::steady_clock::now() < end)
    app.Step();
  BOOST_REQUIRE(!comms.PostedTo("PHELMIVP_MEM").empty());
  BOOST_TEST(comms.PostedTo("PHELMIVP_MEM")[0].GetDouble() == 12345.0);
  BOOST_TEST(comms.PostedTo("PNODEREPORTER_MEM").empty());
  const std::string text = moos::test::appcastText(app);
  BOOST_TEST(contains(text,
                      "  Watch Only Apps: pHelmIvP\n      Ignore Apps: None\n"
                      "Absolute Time Gap: 0.05"),
             text);
  BOOST_TEST(contains(text, "pHelmIvP  4242  12345"), text);
}

// s5_echo's block, comment and all, is accepted as it stands.
BOOST_AUTO_TEST_CASE(the_echo_missions_block_configures_cleanly) {
  UMemWatch app;
  InProcessComms comms("uMemWatch", "echo");
  BOOST_REQUIRE(app.StartUp(
      "uMemWatch",
      MissionFile::fromString(
          moos::test::blockMission("uMemWatch",
                                   "  AppTick   = 4\n  CommsTick = 4\n\n"
                                   "  absolute_time_gap = 1   // In Seconds, Default is 1.\n\n"
                                   "  watch_only = pHelmIvP,pMarineViewer\n"),
          "e.moos"),
      comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, moos::test::appcastText(app));
  BOOST_TEST(contains(moos::test::appcastText(app), "Watch Only Apps: pHelmIvP,pMarineViewer"));
}
