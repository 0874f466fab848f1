#include <boost/test/unit_test.hpp>
#include <cmath>

#include "MarinePIDController.h"

namespace tt = boost::test_tools;

namespace {
MarinePIDConfig alphaConfig() {
  MarinePIDConfig c;
  c.yaw = {0.9, 0.3, 0.3, 0.07, 100};
  c.speed = {1.0, 0.0, 0.0, 0.07, 100};
  c.max_rudder = 100;
  c.max_thrust = 100;
  c.speed_factor = 20;
  c.depth_control = false;
  return c;
}
}  // namespace

BOOST_AUTO_TEST_CASE(waits_for_inputs) {
  MarinePIDController pid;
  pid.setConfig(alphaConfig());
  BOOST_TEST(!pid.step(0));
  pid.setDesiredHeading(90, 0);
  pid.setDesiredSpeed(2, 0);
  BOOST_TEST(!pid.step(0));
  BOOST_TEST(std::string(pid.idleReason(0)) == "no navigation yet");
  pid.setNavHeading(80, 0);
  pid.setNavSpeed(0, 0);
  auto cmd = pid.step(0.05);
  BOOST_REQUIRE(cmd);
  BOOST_TEST(cmd->rudder == 9.0, tt::tolerance(1e-9));  // 0.9 * 10 degrees
  BOOST_TEST(cmd->thrust == 40.0);                      // 2 m/s * speed_factor 20
  BOOST_TEST(!cmd->elevator);
}

BOOST_AUTO_TEST_CASE(turns_the_short_way_and_clips) {
  MarinePIDController pid;
  pid.setConfig(alphaConfig());
  pid.setNavHeading(350, 0);
  pid.setNavSpeed(1, 0);
  pid.setDesiredHeading(10, 0);
  pid.setDesiredSpeed(10, 0);
  auto cmd = pid.step(0);
  BOOST_REQUIRE(cmd);
  BOOST_TEST(cmd->rudder == 18.0, tt::tolerance(1e-9));  // +20 deg to starboard, not -340
  BOOST_TEST(cmd->thrust == 100.0);                      // 200 clipped to maxthrust
  pid.setDesiredHeading(180, 0);
  BOOST_TEST(pid.step(0.05)->rudder <= 100.0);
}

BOOST_AUTO_TEST_CASE(speed_pid_without_speed_factor) {
  MarinePIDConfig c = alphaConfig();
  c.speed_factor = 0;
  c.speed = {10, 0, 0, 0, 100};
  MarinePIDController pid;
  pid.setConfig(c);
  pid.setNavHeading(0, 0);
  pid.setNavSpeed(1, 0);
  pid.setDesiredHeading(0, 0);
  pid.setDesiredSpeed(3, 0);
  BOOST_TEST(pid.step(0)->thrust == 20.0, tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(stops_when_parked_or_stale) {
  MarinePIDController pid;
  pid.setConfig(alphaConfig());
  pid.setNavHeading(0, 0);
  pid.setNavSpeed(0, 0);
  pid.setDesiredHeading(0, 0);
  pid.setDesiredSpeed(1, 0);
  BOOST_TEST(pid.step(1).has_value());
  pid.setHelmDriving(false);
  BOOST_TEST(!pid.step(2));
  BOOST_TEST(std::string(pid.idleReason(2)) == "helm not driving");
  pid.setHelmDriving(true);
  BOOST_TEST(pid.step(3).has_value());
  // No helm posting for longer than helm_stale_time (10 s).
  pid.setNavHeading(0, 20);
  pid.setNavSpeed(0, 20);
  BOOST_TEST(!pid.step(20));
  BOOST_TEST(std::string(pid.idleReason(20)) == "helm input stale");
  pid.setDesiredHeading(0, 20);
  BOOST_TEST(pid.step(20.5).has_value());
  BOOST_TEST(std::string(pid.idleReason(40)) == "helm input stale");
}

namespace {

// A depth-controlling PID with these depth and pitch gains (maxpitch 15, maxelevator 13),
// its vehicle at `depth`, nose level, heading and speed as desired, asked for `wanted` m.
MarinePIDController depthPID(const PIDGains& z, const PIDGains& pitch, double depth,
                             double wanted) {
  MarinePIDConfig c = alphaConfig();
  c.depth_control = true;
  c.z_to_pitch = z;
  c.pitch = pitch;
  c.max_pitch = 15;
  c.max_elevator = 13;
  MarinePIDController pid;
  pid.setConfig(c);
  pid.setNavHeading(0, 0);
  pid.setNavSpeed(1.3, 0);
  pid.setNavDepth(depth, 0);
  pid.setDesiredHeading(0, 0);
  pid.setDesiredSpeed(1.3, 0);
  pid.setDesiredDepth(wanted, 0);
  return pid;
}

}  // namespace

BOOST_AUTO_TEST_CASE(depth_control_dives_with_positive_elevator) {
  MarinePIDController pid = depthPID({1.5, 0, 0.3, 0.004, 15}, {1.5, 0, 1.0, 0, 13}, 0, 20);
  auto cmd = pid.step(0);
  BOOST_REQUIRE(cmd);
  BOOST_REQUIRE(cmd->elevator);
  // Depth error 20 -> pitch 30 rad clipped to 15 deg -> elevator 22.5 clipped to 13.
  BOOST_TEST(*cmd->elevator == 13.0, tt::tolerance(1e-9));
  pid.setNavDepth(25, 0);
  BOOST_TEST(*pid.step(0.05)->elevator < 0.0);
}

// Delta's gains, as the original's log shows them at work: the depth loop's pitch is in
// radians, so 7 m to go asks for the full 15 degrees and the elevator saturates at 13;
// once the nose is 25 degrees down (NAV_PITCH -0.44) it reverses to -13.
BOOST_AUTO_TEST_CASE(delta_gains_saturate_the_elevator) {
  const PIDGains z{0.12, 0.004, 0, 0.05, 15}, pitch{1.5, 0, 1.0, 0, 13};
  MarinePIDController pid = depthPID(z, pitch, 0, 7);
  BOOST_TEST(*pid.step(0)->elevator == 13.0);
  BOOST_TEST(*pid.step(0.05)->elevator == 13.0);
  pid.setNavPitch(-0.44);
  pid.setNavDepth(0.05, 0.1);
  BOOST_TEST(*pid.step(0.1)->elevator == -13.0);
  // Near the depth, nose level, the small pitch asked for gives a small elevator:
  // 0.1 m to go is 0.012 rad = 0.69 deg nose down, times 1.5.
  MarinePIDController near = depthPID(z, pitch, 6.9, 7);
  BOOST_TEST(*near.step(0)->elevator == 1.5 * 0.012 * 180 / M_PI, tt::tolerance(1e-6));
}
