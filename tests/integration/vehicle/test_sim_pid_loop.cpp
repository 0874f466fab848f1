// uSimMarineV22 + pMarinePIDV22 + pNodeReporter against a real MOOSDB under time warp: the
// helm's DESIRED_HEADING/SPEED are poked over the wire and the NAV_* postings must show the
// vehicle turning onto the heading and moving at the speed, and the node reports follow.
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdio>
#include <map>

#include "MOOSDBProcess.h"
#include "MOOSTime.h"
#include "TestProcess.h"
#include "WireTestClient.h"

using moos::test::MOOSDBProcess;
using moos::test::TestProcess;
using moos::test::WireTestClient;

namespace {

constexpr double kWarp = 10;

std::string missionText(int port, const std::string& sim_name, const std::string& pid_name) {
  return "ServerHost = 127.0.0.1\nServerPort = " + std::to_string(port) +
         "\nCommunity = alpha\nMOOSTimeWarp = " + std::to_string(kWarp) +
         "\nTERM_REPORTING = false\nLatOrigin = 43.825300\nLongOrigin = -70.330400\n"
         "ProcessConfig = " +
         sim_name +
         "\n{\n  AppTick = 4\n  CommsTick = 4\n"
         "  start_pos = x=0, y=-20, heading=180, speed=0\n  prefix = NAV\n  turn_rate = 95\n"
         "  thrust_map = 0:0, 20:1, 40:2, 60:3, 80:4, 100:5\n  turn_spd_loss = 0.4\n}\n"
         "ProcessConfig = " +
         pid_name +
         "\n{\n  AppTick = 20\n  CommsTick = 20\n"
         "  depth_control = false\n  yaw_pid_kp = 0.9\n  yaw_pid_kd = 0.3\n  yaw_pid_ki = 0.3\n"
         "  yaw_pid_integral_limit = 0.07\n  speed_pid_kp = 1.0\n  speed_pid_kd = 0.0\n"
         "  speed_pid_ki = 0.0\n  speed_pid_integral_limit = 0.07\n  maxrudder = 100\n"
         "  maxthrust = 100\n  speed_factor = 20\n}\n"
         "ProcessConfig = pNodeReporter\n{\n  AppTick = 4\n  platform_type = kayak\n"
         "  platform_color = yellow\n  platform_length = 4\n}\n";
}

struct TempMission {
  explicit TempMission(const std::string& text) : path(moos::test::writeTempFile(text, ".moos")) {}
  ~TempMission() { std::remove(path.c_str()); }
  std::string path;
};

// Pokes the helm's decision every `repoke` real seconds and keeps the latest NAV_* values,
// until `done` holds or `timeout_s` passes.
bool driveUntil(WireTestClient& helm, double heading, double speed,
                std::map<std::string, double>& nav, std::string& node_report,
                const std::function<bool(const std::map<std::string, double>&)>& done,
                double timeout_s) {
  const double end = MOOSLocalTime() + timeout_s;
  double last_poke = -1;
  while (MOOSLocalTime() < end) {
    if (MOOSLocalTime() - last_poke > 0.2) {
      helm.notify("IVPHELM_STATE", "DRIVE");
      helm.notify("DESIRED_HEADING", heading);
      helm.notify("DESIRED_SPEED", speed);
      last_poke = MOOSLocalTime();
    }
    if (auto packet = helm.receivePacket(0.1)) {
      for (const CMOOSMsg& m : *packet) {
        if (m.IsDouble())
          nav[m.GetKey()] = m.GetDouble();
        else if (m.GetKey() == "NODE_REPORT_LOCAL")
          node_report = m.GetString();
      }
    }
    if (done(nav)) return true;
  }
  return false;
}

void runLoop(const std::string& sim_name, const std::string& pid_name) {
  MOOSDBProcess db({"--moos_time_warp=" + std::to_string(kWarp)}, "Community = alpha\n");
  SetMOOSTimeWarp(kWarp);  // our own postings carry warped stamps like every client's
  TempMission mission(missionText(db.port(), sim_name, pid_name));
  TestProcess sim(sim_name, {mission.path});
  TestProcess pid(pid_name, {mission.path});
  TestProcess reporter("pNodeReporter", {mission.path});

  WireTestClient helm(db.port());
  helm.handshake("pHelmIvP");
  for (const char* v : {"NAV_X", "NAV_Y", "NAV_HEADING", "NAV_SPEED", "NAV_LAT", "NAV_LONG",
                        "DESIRED_THRUST", "DESIRED_RUDDER", "NODE_REPORT_LOCAL"})
    helm.registerVar(v);

  std::map<std::string, double> nav;
  std::string report;
  // Head east at 2 m/s from the start pose (heading 180 at (0,-20)).
  const bool east = driveUntil(
      helm, 90, 2, nav, report,
      [](const std::map<std::string, double>& n) {
        auto get = [&](const char* k) { return n.count(k) ? n.at(k) : NAN; };
        return std::fabs(get("NAV_HEADING") - 90) < 5 && get("NAV_SPEED") > 1.8 &&
               get("NAV_X") > 10;
      },
      30);
  BOOST_TEST_MESSAGE("sim: " << sim.output() << sim.errorOutput());
  BOOST_REQUIRE_MESSAGE(east, "vehicle did not settle east: heading "
                                  << nav["NAV_HEADING"] << " speed " << nav["NAV_SPEED"] << " x "
                                  << nav["NAV_X"]);
  BOOST_TEST(nav["DESIRED_THRUST"] == 40.0);
  BOOST_TEST(nav.count("NAV_LAT"));
  BOOST_TEST(nav["NAV_LONG"] > -70.3304);  // east of the datum

  // Then north: the vehicle turns (through the short way) and y starts growing.
  const double y0 = nav["NAV_Y"];
  const bool north = driveUntil(
      helm, 0, 2, nav, report,
      [y0](const std::map<std::string, double>& n) {
        const double h = n.at("NAV_HEADING");
        return (h < 5 || h > 355) && n.at("NAV_Y") > y0 + 5;
      },
      30);
  BOOST_REQUIRE(north);
  // The node reports describe the same vehicle.
  BOOST_TEST(report.find("NAME=alpha,") == 0u, report);
  BOOST_TEST(report.find("TYPE=kayak") != std::string::npos, report);
  BOOST_TEST(report.find("MODE=DRIVE") != std::string::npos, report);
  BOOST_TEST(report.find("LAT=43.8") != std::string::npos, report);

  // Parking the helm stops the thrust.
  helm.notify("IVPHELM_STATE", "PARK");
  const double end = MOOSLocalTime() + 10;
  bool stopped = false;
  while (!stopped && MOOSLocalTime() < end)
    if (auto packet = helm.receivePacket(0.2))
      for (const CMOOSMsg& m : *packet)
        if (m.GetKey() == "DESIRED_THRUST" && m.IsDouble() && m.GetDouble() == 0) stopped = true;
  BOOST_TEST(stopped);
  SetMOOSTimeWarp(1);
}

}  // namespace

BOOST_AUTO_TEST_CASE(v22_names_turn_and_move_the_vehicle) {
  runLoop("uSimMarineV22", "pMarinePIDV22");
}

BOOST_AUTO_TEST_CASE(legacy_names_turn_and_move_the_vehicle) {
  runLoop("uSimMarine", "pMarinePID");
}
