// uTimerScript as a mission runs it: a MOOSDB on a free port at MOOS time warp 10, the app
// as a child process, a wire client watching what it posts (guide ch. 48).
#include <sys/wait.h>
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "MOOSDBProcess.h"
#include "MOOSTime.h"
#include "TestProcess.h"
#include "WireTestClient.h"

using moos::test::MOOSDBProcess;
using moos::test::TestProcess;
using moos::test::WireTestClient;

namespace {

constexpr double kWarp = 10;

std::string writeMission(const MOOSDBProcess& db, const std::string& block) {
  const std::string path = moos::test::writeTempFile(
      "ServerHost = 127.0.0.1\nServerPort = " + std::to_string(db.port()) +
          "\nCommunity = alpha\nMOOSTimeWarp = " + std::to_string(kWarp) +
          "\nTERM_REPORTING = false\n\nProcessConfig = uTimerScript\n{\n" + block + "}\n",
      ".moos");
  return path;
}

struct TempFile {
  std::string path;
  ~TempFile() { std::remove(path.c_str()); }
};

}  // namespace

// Script time runs at time_warp 2 over MOOS time and starts after delay_start 4 (script
// seconds): events at 10, 20, 30 are seen 7, 12 and 17 MOOS seconds after the start, the
// quit event at 40 after 22, and the app then exits by itself.
BOOST_AUTO_TEST_CASE(pokes_arrive_at_the_warped_and_delayed_times_then_the_app_quits) {
  MOOSDBProcess db({"--moos_time_warp=" + std::to_string(kWarp)});
  TempFile mission{writeMission(db,
                                "  AppTick = 20\n  CommsTick = 20\n  time_warp = 2\n"
                                "  delay_start = 4\n  script_name = ITEST\n"
                                "  event = var=TICK, val=\"at20_$[COUNT]\", time=20\n"
                                "  event = var=TICK, val=\"at10_$[COUNT]\", time=10\n"
                                "  event = var=TICK, val=\"at30_$[COUNT]\", time=30\n"
                                "  event = quit, time=40\n")};
  WireTestClient watch(db.port());
  watch.handshake("uWatch");
  for (const char* var : {"TICK", "UTS_STATUS", "EXITED_NORMALLY"}) watch.registerVar(var);

  TestProcess app("uTimerScript", {mission.path});
  const auto mail = watch.collect(
      [](const CMOOSMsg& m) { return m.GetKey() == "EXITED_NORMALLY"; }, 20);
  // The packet that brings EXITED_NORMALLY may hold a status after it.
  auto exited = std::find_if(mail.begin(), mail.end(),
                             [](const CMOOSMsg& m) { return m.GetKey() == "EXITED_NORMALLY"; });
  BOOST_REQUIRE(exited != mail.end());
  BOOST_TEST(exited->GetString() == "uTimerScript");

  double start = -1;
  std::vector<CMOOSMsg> ticks;
  for (const CMOOSMsg& m : mail) {
    if (m.GetKey() == "UTS_STATUS" && start < 0) {
      start = m.GetTime();  // the first status goes out as the script starts
      BOOST_TEST(m.GetString().find("name=ITEST, elapsed_time=") == 0u, m.GetString());
    }
    if (m.GetKey() == "TICK" && m.GetTime() <= exited->GetTime()) ticks.push_back(m);
  }
  BOOST_REQUIRE(start > 0);
  BOOST_REQUIRE_EQUAL(ticks.size(), 3u);
  // Time order, not file order; $[COUNT] counts the posts before this one.
  const char* values[] = {"at10_0", "at20_1", "at30_2"};
  const double expected[] = {7, 12, 17};
  for (size_t i = 0; i < 3; ++i) {
    BOOST_TEST(ticks[i].GetString() == values[i]);
    // One app tick (1/20 real s = 0.5 MOOS s at warp 10) of slack, plus a little.
    BOOST_TEST(std::abs(ticks[i].GetTime() - start - expected[i]) < 0.6,
               "at " << ticks[i].GetTime() - start << ", expected " << expected[i]);
  }
  BOOST_TEST(std::abs(exited->GetTime() - start - 22.0) < 0.6);

  const auto status = app.waitExit(10);
  BOOST_REQUIRE(status.has_value());
  BOOST_TEST(WIFEXITED(*status));
  BOOST_TEST(WEXITSTATUS(*status) == 0);
}

// The cue variables over the wire: a paused script with its only event far ahead posts it
// once forwarded to it and unpaused, and a status shows the pause.
BOOST_AUTO_TEST_CASE(forward_and_unpause_cues_from_another_client_release_the_event) {
  MOOSDBProcess db({"--moos_time_warp=" + std::to_string(kWarp)});
  TempFile mission{writeMission(db,
                                "  AppTick = 20\n  paused = true\n"
                                "  event = var=LATE, val=\"came\", time=100000\n")};
  WireTestClient watch(db.port());
  watch.handshake("uWatch");
  watch.registerVar("UTS_STATUS");
  watch.registerVar("LATE");
  TestProcess app("uTimerScript", {mission.path});
  auto mail = watch.collect([](const CMOOSMsg& m) { return m.GetKey() == "UTS_STATUS"; }, 10);
  BOOST_REQUIRE(!mail.empty());
  BOOST_TEST(mail.back().GetString().find("paused=true") != std::string::npos);

  watch.notify("UTS_FORWARD", 0.0);
  watch.notify("UTS_PAUSE", "false");
  mail = watch.collect([](const CMOOSMsg& m) { return m.GetKey() == "LATE"; }, 10);
  auto late = std::find_if(mail.begin(), mail.end(),
                           [](const CMOOSMsg& m) { return m.GetKey() == "LATE"; });
  BOOST_REQUIRE(late != mail.end());
  BOOST_TEST(late->GetString() == "came");
  BOOST_TEST(app.running());  // no quit event: the app stays
}
