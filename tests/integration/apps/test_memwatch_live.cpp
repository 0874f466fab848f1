// uMemWatch against a real MOOSDB at warp 10: a client that posts its process id on
// <NAME>_PID (as the original's pHelmIvP posts PHELMIVP_PID) gets <NAME>_MEM, its resident
// memory read from /proc, about every absolute_time_gap real seconds; a client outside
// watch_only gets nothing.
#include <unistd.h>

#include <boost/test/unit_test.hpp>

#include "LiveMission.h"
#include "MOOSTime.h"
#include "ProcessMonitor.h"
#include "TestProcess.h"

using namespace moos::test;

BOOST_AUTO_TEST_CASE(memory_of_an_app_posting_its_pid) {
  constexpr double kWarp = 10;
  MOOSDBProcess db({"--moos_time_warp=10"}, "Community = alpha\n");
  SetMOOSTimeWarp(kWarp);
  LiveMission mission(db, kWarp,
                      "ProcessConfig = uMemWatch\n{\n  AppTick = 4\n  CommsTick = 4\n"
                      "  absolute_time_gap = 0.5\n  watch_only = uFakeHelm\n}\n");
  Observer fake(db.port(), "uFakeHelm", {"UFAKEHELM_MEM", "UOTHER_MEM"});
  Observer other(db.port(), "uOther", {});
  TestProcess app("uMemWatch", {mission.path});
  // Post the pids until uMemWatch has subscribed (it learns the clients from DB_CLIENTS).
  BOOST_REQUIRE_MESSAGE(fake.waitFor(
                            [&] {
                              fake.client().notify("UFAKEHELM_PID", double(::getpid()));
                              other.client().notify("UOTHER_PID", double(::getpid()));
                              return fake.on("UFAKEHELM_MEM").size() >= 3;
                            },
                            30),
                        app.errorOutput());
  const auto mem = fake.on("UFAKEHELM_MEM");
  const double rss = readProcessMemory("/proc/self/status").rss_kb;
  BOOST_TEST(mem.back().GetDouble() > 0.5 * rss);
  BOOST_TEST(mem.back().GetDouble() < 2.0 * rss);
  // 0.5 s of real time is 5 s of MOOS time apart.
  const double apart = mem[2].GetTime() - mem[1].GetTime();
  BOOST_TEST(apart > 4.0);
  BOOST_TEST(apart < 8.0);
  BOOST_TEST(fake.on("UOTHER_MEM").empty());
}
