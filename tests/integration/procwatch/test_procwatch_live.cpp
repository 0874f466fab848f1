// A MOOSDB under time warp with uSimMarineV22, uSimCurrent and uProcessWatch as child
// processes: the current drifts the idle vehicle east, and killing uSimCurrent turns
// PROC_WATCH_SUMMARY from "All Present" into "AWOL: uSimCurrent" until it is restarted.
#include <boost/test/unit_test.hpp>
#include <csignal>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <regex>

#include "MOOSDBProcess.h"
#include "MOOSTime.h"
#include "TestProcess.h"
#include "WireTestClient.h"

using moos::test::MOOSDBProcess;
using moos::test::TestProcess;
using moos::test::WireTestClient;

namespace {
constexpr double kWarp = 10;

struct TempFile {
  TempFile(const std::string& text, const std::string& suffix)
      : path(moos::test::writeTempFile(text, suffix)) {}
  ~TempFile() { std::remove(path.c_str()); }
  std::string path;
};

std::string missionText(int port, const std::string& field_path) {
  return "ServerHost = 127.0.0.1\nServerPort = " + std::to_string(port) +
         "\nCommunity = alpha\nMOOSTimeWarp = " + std::to_string(kWarp) +
         "\nTERM_REPORTING = false\n"
         "ProcessConfig = uSimMarineV22\n{\n  AppTick = 10\n  CommsTick = 10\n"
         "  start_pos = x=0, y=0, heading=0, speed=0\n  prefix = NAV\n}\n"
         "ProcessConfig = uSimCurrent\n{\n  AppTick = 10\n  CommsTick = 10\n"
         "  current_field = " +
         field_path +
         "\n}\n"
         "ProcessConfig = uProcessWatch\n{\n  AppTick = 4\n  CommsTick = 4\n"
         "  watch_all = true\n  nowatch = uXMS*\n}\n";
}

// The latest value of every variable the observer hears, and every PROC_WATCH_EVENT.
struct Observer {
  explicit Observer(int port) : client(port) {
    client.handshake("uXMS_test");
    for (const char* v : {"PROC_WATCH_SUMMARY", "PROC_WATCH_EVENT", "DRIFT_VECTOR", "NAV_X",
                          "NAV_Y", "USC_CFIELD_SUMMARY"})
      client.registerVar(v);
  }

  bool waitFor(const std::function<bool()>& done, double timeout_s) {
    const double end = MOOSLocalTime() + timeout_s;
    while (!done()) {
      if (MOOSLocalTime() > end) return false;
      if (auto packet = client.receivePacket(0.1)) {
        for (const CMOOSMsg& m : *packet) {
          latest[m.GetKey()] = m.GetAsString();
          if (m.IsDouble()) numbers[m.GetKey()] = m.GetDouble();
          if (m.GetKey() == "PROC_WATCH_EVENT") events.push_back(m.GetString());
        }
      }
    }
    return true;
  }
  bool waitForValue(const std::string& var, const std::string& value, double timeout_s) {
    return waitFor([&] { return latest.count(var) && latest[var] == value; }, timeout_s);
  }
  bool sawEvent(const std::string& text) const {
    for (const std::string& e : events)
      if (e == text) return true;
    return false;
  }

  WireTestClient client;
  std::map<std::string, std::string> latest;
  std::map<std::string, double> numbers;
  std::vector<std::string> events;
};
}  // namespace

BOOST_AUTO_TEST_CASE(current_drifts_the_vehicle_and_a_killed_app_is_reported_awol) {
  MOOSDBProcess db({"--moos_time_warp=" + std::to_string(kWarp)}, "Community = alpha\n");
  SetMOOSTimeWarp(kWarp);
  TempFile field("// a steady eastward current\n0, 0, 90, 0.5\n", ".cfd");
  TempFile mission(missionText(db.port(), field.path), ".moos");

  Observer obs(db.port());
  TestProcess watch("uProcessWatch", {mission.path});
  TestProcess sim("uSimMarineV22", {mission.path});
  auto current =
      std::make_unique<TestProcess>("uSimCurrent", std::vector<std::string>{mission.path});

  // The current reaches the simulator: an idle vehicle drifts east.
  const bool drifted =
      obs.waitFor([&] { return obs.numbers.count("NAV_X") && obs.numbers["NAV_X"] > 3; }, 30);
  BOOST_TEST_MESSAGE("uSimCurrent: " << current->output() << current->errorOutput());
  BOOST_REQUIRE_MESSAGE(drifted, "NAV_X " << obs.latest["NAV_X"]);
  BOOST_TEST(obs.latest["DRIFT_VECTOR"] == "90, 0.5");
  BOOST_TEST(obs.latest["USC_CFIELD_SUMMARY"] == "samples=1,radius=unlimited");
  BOOST_TEST(std::abs(obs.numbers["NAV_Y"]) < 0.5);

  BOOST_REQUIRE(obs.waitFor(
      [&] { return obs.sawEvent("Noted to be present: [uSimCurrent]"); }, 20));
  BOOST_REQUIRE(obs.waitForValue("PROC_WATCH_SUMMARY", "All Present", 20));
  BOOST_TEST(obs.sawEvent("Noted to be present: [uSimMarineV22]"));

  // The appcast shows the CPU load the simulator reports in its USIMMARINEV22_STATUS.
  const std::regex sim_row(R"(uSimMarineV22\s+DB\s+OK\s+[0-9.]+\s+[0-9.]+)");
  obs.client.registerVar("APPCAST");
  obs.client.notify("APPCAST_REQ", "node=alpha,app=uProcessWatch,duration=30,key=test,thresh=any");
  const bool cpu_shown =
      obs.waitFor([&] { return std::regex_search(obs.latest["APPCAST"], sim_row); }, 20);
  BOOST_TEST(cpu_shown, obs.latest["APPCAST"]);

  current->stop(SIGKILL);
  BOOST_TEST(obs.waitForValue("PROC_WATCH_SUMMARY", "AWOL: uSimCurrent", 20),
             obs.latest["PROC_WATCH_SUMMARY"]);
  BOOST_TEST(obs.sawEvent("Process [uSimCurrent] is missing."));

  current = std::make_unique<TestProcess>("uSimCurrent", std::vector<std::string>{mission.path});
  BOOST_TEST(obs.waitForValue("PROC_WATCH_SUMMARY", "All Present", 20),
             obs.latest["PROC_WATCH_SUMMARY"]);
  BOOST_TEST(obs.sawEvent("Resurrected: [uSimCurrent]"));
  BOOST_TEST(!obs.sawEvent("Noted to be present: [uXMS_test]"));  // nowatch
}
