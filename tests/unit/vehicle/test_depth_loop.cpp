// The simulator's depth model and the PID's depth loop together, at the original's timing
// (the PID at 20 Hz, the simulator at 10 Hz, each seeing the other's latest post), with the
// Delta mission's gains: the dive the original's reference log shows, and a deep target
// reached with the elevator saturated.
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <vector>

#include "MarinePIDController.h"
#include "MarineSimModel.h"

namespace {

struct DepthLoop {
  MarineSimModel sim;
  MarinePIDController pid;
  double thrust = 0, rudder = 0, elevator = 0;
  std::vector<double> depth_each_second;
  std::vector<double> elevators;

  explicit DepthLoop(double desired_depth) {
    // delta.moos: uSimMarine with max_depth_rate 5, max_depth_rate_speed 2, buoyancy 0.025,
    // thrust factor 20; pMarinePID with speed_factor 20 and its depth gains.
    sim.params().generation = SimGeneration::Legacy;
    sim.params().max_depth_rate = 5;
    sim.params().max_depth_rate_speed = 2;
    ThrustMap map;
    map.clear();
    map.addPair(100, 5);
    sim.setThrustMap(map);
    MarinePIDConfig c;
    c.yaw = {0.5, 0, 0, 0.07, 100};
    c.speed_factor = 20;
    c.depth_control = true;
    c.z_to_pitch = {0.12, 0.004, 0, 0.05, 15};
    c.pitch = {1.5, 0, 1.0, 0, 13};
    c.max_pitch = 15;
    c.max_elevator = 13;
    c.helm_stale_time = 0;
    c.nav_stale_time = 0;
    pid.setConfig(c);
    sim.setState({0, 0, 180, 0, 0});  // Delta's start: heading 180, as the helm asks
    pid.setDesiredHeading(180, 0);
    pid.setDesiredSpeed(1.3, 0);
    pid.setDesiredDepth(desired_depth, 0);
  }

  // `seconds` of mission: a PID step every 0.05 s, a simulator step every 0.1 s.
  void run(double seconds) {
    for (int k = 1; k <= static_cast<int>(seconds * 20 + 0.5); ++k) {
      const double t = k * 0.05;
      const VehicleState& s = sim.state();
      pid.setNavHeading(s.heading, t);
      pid.setNavSpeed(s.speed, t);
      pid.setNavDepth(s.depth, t);
      pid.setNavPitch(s.pitch);
      if (auto cmd = pid.step(t)) {
        thrust = cmd->thrust;
        rudder = cmd->rudder;
        elevator = cmd->elevator.value_or(0);
        elevators.push_back(elevator);
      }
      if (k % 2 == 0) sim.propagate(0.1, {thrust, rudder, elevator});
      if (k % 20 == 0) depth_each_second.push_back(sim.state().depth);
    }
  }
};

}  // namespace

// Asked for 7 m (Delta's ceiling), as the original's log: 1.13, 2.27, 3.48, 4.76 m at 5, 10,
// 15, 20 s, the elevator saturated from the first step and then swinging +-13 each step.
BOOST_AUTO_TEST_CASE(delta_dive_as_the_original) {
  DepthLoop loop(7);
  loop.run(60);
  const double original[] = {1.13, 2.27, 3.48, 4.76};
  BOOST_TEST_MESSAGE("depth at 5, 10, 15, 20 s: "
                     << loop.depth_each_second[4] << ", " << loop.depth_each_second[9] << ", "
                     << loop.depth_each_second[14] << ", " << loop.depth_each_second[19]);
  for (int i = 0; i < 4; ++i)
    BOOST_TEST(loop.depth_each_second[5 * (i + 1) - 1] == original[i],
               boost::test_tools::tolerance(0.12));
  BOOST_TEST(loop.elevators.front() == 13.0);
  // Settled at 7 m within the half metre the original holds.
  for (int s = 35; s < 60; ++s) BOOST_TEST(std::fabs(loop.depth_each_second[s] - 7) < 0.8);
  BOOST_TEST(loop.sim.state().pitch != 0.0);  // NAV_PITCH has something to say
}

// Asked for 38 m, the elevator saturates and the vehicle gets there (no levelling off short
// of it), then holds it.
BOOST_AUTO_TEST_CASE(deep_target_reached) {
  DepthLoop loop(38);
  loop.run(240);
  size_t saturated = 0;
  for (size_t i = 0; i < 200; ++i) saturated += std::fabs(loop.elevators[i]) == 13 ? 1 : 0;
  BOOST_TEST(saturated == 200u);  // the first 10 s
  double reached = -1;
  for (size_t s = 0; s < loop.depth_each_second.size(); ++s)
    if (reached < 0 && loop.depth_each_second[s] >= 37) reached = s + 1.0;
  BOOST_TEST_MESSAGE("37 m after " << reached << " s");
  BOOST_TEST(reached > 0);
  BOOST_TEST(reached < 180);
  for (size_t s = 200; s < loop.depth_each_second.size(); ++s)
    BOOST_TEST(std::fabs(loop.depth_each_second[s] - 38) < 1.5);
}
