#include <boost/test/unit_test.hpp>

#include "InProcessComms.h"
#include "PMarinePID.h"

namespace {
// The pMarinePIDV22 block of the real alpha.moos, tabs included.
const char* kMission =
    "TERM_REPORTING = false\n"
    "ProcessConfig = pMarinePIDV22\n{\n"
    "  AppTick    = 20\n  CommsTick  = 20\n  verbose       = true\n  depth_control = false\n"
    "  // SIM_INSTABILITY = 20\n"
    "  yaw_pid_kp\t\t = 0.9\n  yaw_pid_kd\t\t = 0.3\n  yaw_pid_ki\t\t = 0.3\n"
    "  yaw_pid_integral_limit = 0.07\n"
    "  speed_pid_kp\t\t = 1.0\n  speed_pid_kd\t\t = 0.0\n  speed_pid_ki\t\t = 0.0\n"
    "  speed_pid_integral_limit = 0.07\n"
    "  maxrudder    = 100\n  maxthrust    = 100\n  speed_factor = 20\n}\n";

size_t count(const InProcessComms& c, const std::string& var) { return c.PostedTo(var).size(); }
}  // namespace

BOOST_AUTO_TEST_CASE(commands_while_driving_then_rests_when_parked) {
  PMarinePID app;
  InProcessComms comms("pMarinePIDV22", "alpha");
  BOOST_REQUIRE(app.StartUp("pMarinePIDV22", MissionFile::fromString(kMission, "a.moos"), comms));
  BOOST_TEST(app.controller().config().yaw.kp == 0.9);
  BOOST_TEST(app.controller().config().speed_factor == 20.0);
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u);
  comms.Connect();
  app.Step();
  BOOST_TEST(count(comms, "DESIRED_RUDDER") == 0u);  // nothing to act on yet

  comms.Deliver("IVPHELM_STATE", "DRIVE");
  comms.Deliver("NAV_HEADING", 180.0);
  comms.Deliver("NAV_SPEED", 0.0);
  comms.Deliver("DESIRED_HEADING", 200.0);
  comms.Deliver("DESIRED_SPEED", 2.0);
  app.Step();
  BOOST_REQUIRE(count(comms, "DESIRED_RUDDER") == 1u);
  BOOST_TEST(comms.PostedTo("DESIRED_RUDDER").back().GetDouble() == 18.0,
             boost::test_tools::tolerance(1e-9));
  BOOST_TEST(comms.PostedTo("DESIRED_THRUST").back().GetDouble() == 40.0);
  BOOST_TEST(count(comms, "DESIRED_ELEVATOR") == 0u);

  comms.Deliver("IVPHELM_STATE", "PARK");
  app.Step();
  BOOST_TEST(comms.PostedTo("DESIRED_THRUST").back().GetDouble() == 0.0);
  BOOST_TEST(comms.PostedTo("DESIRED_RUDDER").back().GetDouble() == 0.0);
  const size_t after_park = count(comms, "DESIRED_THRUST");
  app.Step();
  app.Step();
  BOOST_TEST(count(comms, "DESIRED_THRUST") == after_park);  // quiet while parked

  comms.Deliver("IVPHELM_STATE", "DRIVE");
  comms.Deliver("DESIRED_SPEED", 1.0);
  comms.Deliver("NAV_SPEED", 0.5);
  app.Step();
  BOOST_TEST(comms.PostedTo("DESIRED_THRUST").back().GetDouble() == 20.0);
  comms.Deliver("MOOS_MANUAL_OVERIDE", "true");
  app.Step();
  BOOST_TEST(comms.PostedTo("DESIRED_THRUST").back().GetDouble() == 0.0);
}

BOOST_AUTO_TEST_CASE(bad_mail_and_config_do_not_crash) {
  const char* bad =
      "ProcessConfig = pMarinePID\n{\n  maxrudder = 300\n  yaw_pid_kp = fast\n"
      "  no_such = 1\n}\n";
  PMarinePID app;
  InProcessComms comms("pMarinePID", "alpha");
  BOOST_REQUIRE(app.StartUp("pMarinePID", MissionFile::fromString(bad, "b.moos"), comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() >= 3u);
  comms.Connect();
  comms.Deliver("DESIRED_HEADING", "north");
  comms.Deliver("MOOS_MANUAL_OVERRIDE", "maybe");
  app.Step();
  BOOST_TEST(count(comms, "DESIRED_RUDDER") == 0u);
}
