// uPlayback into a real MOOSDB, on logs the test writes: values arrive in order, under the
// logged sources, at the log's pace x the speed, after PLAYBACK_DB_TIME; filters; pause, step
// and seek posted to PLAYBACK_CMD.
#include <boost/test/unit_test.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "LiveMission.h"
#include "MOOSDBProcess.h"
#include "TestProcess.h"

using namespace moos::test;

namespace {

// NAV_X = 0..10 every 0.5 log seconds from uSimMarineV22, and a helm post at each whole second.
std::string writeLog() {
  std::string body = "%% LOGSTART   5000\n";
  char line[128];
  for (int i = 0; i <= 10; ++i) {
    std::snprintf(line, sizeof line, "%.2f NAV_X uSimMarineV22 %d \n", i * 0.5, i);
    body += line;
    if (i % 2 == 0) {
      std::snprintf(line, sizeof line, "%.2f MODE pHelmIvP:%d:survey TRANSIT \n", i * 0.5, i);
      body += line;
    }
  }
  return writeTempFile(body, ".alog");
}

double wall() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

BOOST_AUTO_TEST_CASE(values_in_order_under_their_sources_at_the_logs_pace) {
  MOOSDBProcess db;
  const std::string log = writeLog();
  WireTestClient obs(db.port());
  obs.handshake("observer");
  obs.registerVar("NAV_X");
  obs.registerVar("MODE");
  obs.registerVar("PLAYBACK_DB_TIME");
  TestProcess play("uPlayback", {log, "--port=" + std::to_string(db.port()), "--speed=5"});
  std::vector<std::pair<double, CMOOSMsg>> got;  // arrival (wall), message
  int navs = 0;
  while (navs < 11) {
    auto packet = obs.receivePacket(10);
    BOOST_REQUIRE_MESSAGE(packet, "no more mail after " << navs << " NAV_X");
    for (CMOOSMsg& m : *packet) {
      if (m.GetMsgType() != MOOS_NOTIFY) continue;
      navs += m.GetKey() == "NAV_X";
      got.emplace_back(wall(), m);
    }
  }
  BOOST_REQUIRE(play.waitExit(20).has_value());
  std::remove(log.c_str());
  std::vector<double> nav_arrivals;
  double last_db_time = -1;
  for (const auto& [t, m] : got) {
    if (m.GetKey() == "PLAYBACK_DB_TIME") {
      BOOST_TEST(m.GetDouble() >= last_db_time);
      last_db_time = m.GetDouble();
    } else if (m.GetKey() == "NAV_X") {
      BOOST_TEST(m.GetDouble() == static_cast<double>(nav_arrivals.size()));  // in order
      BOOST_TEST(m.GetSource() == "uSimMarineV22");
      // Its batch's log time came first.
      BOOST_TEST(last_db_time == 0.5 * static_cast<double>(nav_arrivals.size()));
      nav_arrivals.push_back(t);
    } else if (m.GetKey() == "MODE") {
      BOOST_TEST(m.GetSource() == "pHelmIvP");
      BOOST_TEST(m.GetString() == "TRANSIT");
    }
  }
  // 5 log seconds at 5x: one second, NAV_X every 0.1 s.
  BOOST_TEST(nav_arrivals.back() - nav_arrivals.front() == 1.0, boost::test_tools::tolerance(0.25));
  int near = 0;
  for (size_t i = 1; i < nav_arrivals.size(); ++i)
    near += std::abs(nav_arrivals[i] - nav_arrivals[i - 1] - 0.1) < 0.04;
  BOOST_TEST(near >= 7);  // most gaps are the log's, a loaded machine notwithstanding
}

BOOST_AUTO_TEST_CASE(filters_pause_step_and_seek) {
  MOOSDBProcess db;
  LiveMission m(db, 1, "");
  const std::string log = writeLog();
  Observer obs(db.port(), "observer", {"NAV_X", "MODE"});
  TestProcess play("uPlayback", {log, m.path, "--paused", "--src=uSim*", "--speed=1"});
  auto poke = [&](const std::string& cmd) {
    TestProcess p("uPokeDB", {m.path, "PLAYBACK_CMD=" + cmd});
    BOOST_REQUIRE(p.waitExit(20).has_value());
  };
  poke("step");
  BOOST_REQUIRE(obs.waitFor([&] { return obs.on("NAV_X").size() == 1; }, 10));
  BOOST_TEST(obs.latest("NAV_X") == "0");
  poke("step");
  BOOST_REQUIRE(obs.waitFor([&] { return obs.on("NAV_X").size() == 2; }, 10));
  BOOST_TEST(obs.latest("NAV_X") == "1");
  poke("seek=4");
  poke("speed=0");
  poke("resume");
  BOOST_REQUIRE(play.waitExit(20).has_value());
  BOOST_REQUIRE(obs.waitFor([&] { return obs.latest("NAV_X") == "10"; }, 10));
  const auto navs = obs.on("NAV_X");
  BOOST_REQUIRE(navs.size() == 5u);  // 0, 1, then 8, 9, 10 from log time 4
  BOOST_TEST(navs[2].GetDouble() == 8.0);
  BOOST_TEST(obs.on("MODE").empty());  // not from uSim*
  std::remove(log.c_str());
}
