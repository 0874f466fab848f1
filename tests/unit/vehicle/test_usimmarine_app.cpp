#include <boost/test/unit_test.hpp>
#include <chrono>
#include <thread>

#include "InProcessComms.h"
#include "USimMarine.h"

namespace {
const char* kMission = R"(Community = alpha
LatOrigin  = 43.825300
LongOrigin = -70.330400
TERM_REPORTING = false
ProcessConfig = uSimMarineV22
{
  AppTick  	= 4
  CommsTick	= 4
  start_pos     = x=0, y=-20, heading=180, speed=0
  prefix        = NAV
  turn_rate     = 95
  thrust_map    = 0:0, 20:1, 40:2, 60:3, 80:4, 100:5
  turn_spd_loss = 0.4
  drift_x = 1
  drift_vector = 0, 0
}
)";

double last(const InProcessComms& c, const std::string& var) {
  auto m = c.PostedTo(var);
  BOOST_REQUIRE_MESSAGE(!m.empty(), "nothing posted to " + var);
  return m.back().GetDouble();
}

void pause(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }
}  // namespace

BOOST_AUTO_TEST_CASE(alpha_configuration_moves_the_vehicle) {
  USimMarine app;
  InProcessComms comms("uSimMarineV22", "alpha");
  BOOST_REQUIRE(app.StartUp("uSimMarineV22", MissionFile::fromString(kMission, "a.moos"), comms));
  comms.Connect();
  app.Step();
  BOOST_TEST(app.prefix() == "NAV_");
  BOOST_TEST(last(comms, "NAV_X") == 0.0);
  BOOST_TEST(last(comms, "NAV_Y") == -20.0);
  BOOST_TEST(last(comms, "NAV_HEADING") == 180.0);
  BOOST_TEST(last(comms, "NAV_LAT") == 43.825300 - 20 / 111100.0,
             boost::test_tools::tolerance(1e-6));
  BOOST_TEST(comms.Subscriptions().has("DESIRED_THRUST"));
  // drift_vector came last in the block, so it replaced drift_x.
  BOOST_TEST(app.model().params().drift_x == 0.0);

  comms.Deliver("DESIRED_THRUST", 100.0);
  comms.Deliver("DESIRED_RUDDER", 50.0);
  for (int i = 0; i < 5; ++i) {
    pause(0.05);
    app.Step();
  }
  BOOST_TEST(last(comms, "NAV_SPEED") > 0.0);
  BOOST_TEST(last(comms, "NAV_HEADING") > 180.0);  // positive rudder turns to starboard
  BOOST_TEST(last(comms, "NAV_Y") < -20.0);
  BOOST_TEST(!comms.PostedTo("NAV_YAW").empty());
}

BOOST_AUTO_TEST_CASE(reset_pause_and_drift_mail) {
  USimMarine app;
  InProcessComms comms("uSimMarineV22", "alpha");
  BOOST_REQUIRE(app.StartUp("uSimMarineV22", MissionFile::fromString(kMission, "a.moos"), comms));
  comms.Connect();
  app.Step();
  comms.Deliver("USM_RESET", "x=200, y=250, speed=0.4, heading=135, depth=10");
  comms.Deliver("USM_SIM_PAUSED", "true");
  app.Step();
  BOOST_TEST(last(comms, "NAV_RESET_COUNT") == 1.0);
  BOOST_TEST(last(comms, "NAV_X") == 200.0);
  pause(0.05);
  app.Step();
  BOOST_TEST(last(comms, "NAV_X") == 200.0);  // paused: no motion
  comms.Deliver("DRIFT_VECTOR", "90, 1.5");
  comms.Deliver("DRIFT_VECTOR_MULT", 2.0);
  comms.Deliver("USM_SIM_PAUSED", "false");
  app.Step();
  BOOST_TEST(comms.PostedTo("USM_DRIFT_SUMMARY").back().GetString() ==
             "ang=90, mag=3, xmag=3, ymag=0");
  // Garbage is reported, not fatal.
  comms.Deliver("DESIRED_THRUST", "lots");
  comms.Deliver("USM_RESET", "teleport");
  comms.Deliver("DRIFT_VECTOR_ADD", "x");
  app.Step();
  BOOST_TEST(last(comms, "NAV_X") >= 200.0);
}

BOOST_AUTO_TEST_CASE(bad_configuration_warns) {
  const char* bad = R"(ProcessConfig = uSimMarineV22
{
  turn_rate = 150
  thrust_map = 20:1, 10:3
  frobnicate = 1
}
)";
  USimMarine app;
  InProcessComms comms("uSimMarineV22", "alpha");
  BOOST_REQUIRE(app.StartUp("uSimMarineV22", MissionFile::fromString(bad, "b.moos"), comms));
  BOOST_TEST(app.model().params().turn_rate == 70.0);  // out of range: default kept
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() >= 2u);
}

// The original still takes force_x/force_y (and force_vector, force_theta), the drift
// parameters' old names, with a deprecation warning.
BOOST_AUTO_TEST_CASE(old_drift_names_work_with_a_warning) {
  const char* old = R"(LatOrigin = 43.8253
LongOrigin = -70.3304
ProcessConfig = uSimMarineV22
{
  prefix  = NAV
  force_x = 1.5
  force_y = -0.5
  force_theta = 2
}
)";
  USimMarine app;
  InProcessComms comms("uSimMarineV22", "alpha");
  BOOST_REQUIRE(app.StartUp("uSimMarineV22", MissionFile::fromString(old, "o.moos"), comms));
  BOOST_TEST(app.model().params().drift_x == 1.5);
  BOOST_TEST(app.model().params().drift_y == -0.5);
  BOOST_TEST(app.model().params().rotate_speed == 2.0);
  const auto& warnings = app.GetAppCast().getConfigWarnings();
  BOOST_REQUIRE_EQUAL(warnings.size(), 3u);
  BOOST_TEST(warnings[0] == "force_x is deprecated: use drift_x");
  BOOST_TEST(warnings[1] == "force_y is deprecated: use drift_y");
  comms.Connect();
  app.Step();
  pause(0.05);
  app.Step();
  BOOST_TEST(last(comms, "NAV_X") > 0.0);  // drifting east
  BOOST_TEST(last(comms, "NAV_Y") < 0.0);
}

// A UUV: the elevator dives it and NAV_PITCH says how steeply; NAV_Z is minus the depth.
BOOST_AUTO_TEST_CASE(elevator_dives_and_pitch_is_posted) {
  const char* uuv = R"(ProcessConfig = uSimMarine
{
  AppTick = 10
  prefix = NAV
  max_depth_rate = 5
  max_depth_rate_speed = 2.0
}
)";
  USimMarine app(SimGeneration::Legacy);
  InProcessComms comms("uSimMarine", "henry");
  BOOST_REQUIRE(app.StartUp("uSimMarine", MissionFile::fromString(uuv, "d.moos"), comms));
  comms.Connect();
  app.Step();
  BOOST_TEST(last(comms, "NAV_PITCH") == 0.0);
  comms.Deliver("DESIRED_THRUST", 26.0);
  comms.Deliver("DESIRED_ELEVATOR", 13.0);
  for (int i = 0; i < 3; ++i) {
    pause(0.05);
    app.Step();
  }
  BOOST_TEST(last(comms, "NAV_DEPTH") > 0.0);
  BOOST_TEST(last(comms, "NAV_Z") == -last(comms, "NAV_DEPTH"));
  BOOST_TEST(last(comms, "NAV_PITCH") < -0.1);  // nose down
}
