#include <boost/test/unit_test.hpp>
#include <cmath>

#include "MarineSimModel.h"

namespace tt = boost::test_tools;

namespace {

// A vehicle model with the 100:5 map of both fixture simulators and the given generation.
MarineSimModel model(SimGeneration generation) {
  MarineSimModel m;
  m.params().generation = generation;
  ThrustMap map;
  BOOST_REQUIRE(map.setFromString("0:0, 20:1, 40:2, 60:3, 80:4, 100:5"));
  m.setThrustMap(map);
  return m;
}

}  // namespace

// uSimMarine turns as the guide's formula says (the original's Bravo log matches it to
// 4 digits): 50 * 70/100 * 0.25 = 8.75, scaled by (1 + (|thrust|-50)/50).
BOOST_AUTO_TEST_CASE(legacy_heading_is_the_guide_formula) {
  MarineSimModel m = model(SimGeneration::Legacy);
  m.params().turn_rate = 70;
  const double dt = 0.25;
  BOOST_TEST(m.nextHeading(dt, {100, 50, 0}) == 17.5, tt::tolerance(1e-9));
  BOOST_TEST(m.nextHeading(dt, {50, 50, 0}) == 8.75, tt::tolerance(1e-9));
  BOOST_TEST(m.nextHeading(dt, {0, 50, 0}) == 0.0);
  BOOST_TEST(m.nextHeading(dt, {-100, 50, 0}) == 360 - 17.5, tt::tolerance(1e-9));
  m.params().rotate_speed = 4;  // +1 degree over dt
  BOOST_TEST(m.nextHeading(dt, {50, 50, 0}) == 9.75, tt::tolerance(1e-9));
}

// uSimMarineV22 turns in proportion to the speed driven, a full turn at the map's top
// speed. The original's Alpha log: rudder -63.97, thrust 24, turn_rate 95, turn loss 0.4
// turn the vehicle by 2.62 degrees in 0.5 s.
BOOST_AUTO_TEST_CASE(v22_heading_scales_with_speed) {
  MarineSimModel m = model(SimGeneration::V22);
  m.params().turn_rate = 95;
  m.params().turn_loss = 0.4;
  m.setState({0, -20, 180, 0, 0});
  BOOST_TEST(m.nextHeading(0.5, {24, -63.97, 0}) == 180 - 2.62, tt::tolerance(1e-3));
  // At full thrust and no turn loss it is the guide's formula again.
  m.params().turn_loss = 0;
  BOOST_TEST(m.nextHeading(0.25, {100, 50, 0}) == 180 + 50 * 0.95 * 0.25 * 2, tt::tolerance(1e-9));
}

// The driven speed follows the guide (map, turn loss, rate limits, the original's default
// of no acceleration limit); the speed after the step is its mean with the previous one,
// which is what the original posts and carries on from (Bravo: 0, 0.76, 1.15, 1.35, 1.46
// m/s at thrust 40, rudder -28).
BOOST_AUTO_TEST_CASE(speed_closes_half_the_gap_each_step) {
  MarineSimModel m = model(SimGeneration::Legacy);
  BOOST_TEST(m.params().max_acceleration == 0.0);
  BOOST_TEST(m.drivenSpeed(0.1, {40, -28, 0}) == 2 * (1 - 0.28 * 0.85), tt::tolerance(1e-9));
  const double speeds[] = {0.76, 1.15, 1.35, 1.46};
  double rudder = -28;
  for (double expected : speeds) {
    m.propagate(0.1, {40, rudder, 0});
    BOOST_TEST(m.state().speed == expected, tt::tolerance(0.01));
    rudder += 0.8;
  }
  // Decelerating, the driven speed falls at max_deceleration and the mean follows at half
  // of it (Alpha and Delta: 0.25 m/s^2 with the default 0.5).
  m.setState({0, 0, 0, 2.0, 0});
  m.propagate(0.5, {0, 0, 0});
  BOOST_TEST(m.state().speed == 2.0 - 0.125, tt::tolerance(1e-9));
  m.params().max_acceleration = 0.5;
  m.setState({0, 0, 0, 0, 0});
  BOOST_TEST(m.drivenSpeed(0.25, {50, 0, 0}) == 0.125, tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(position_uses_the_mean_heading) {
  MarineSimModel m;
  VehicleState prev{0, 0, 359, 2, 0};
  double x = 0, y = 0;
  m.nextPosition(1.0, prev, 2, 1, x, y);
  // Mean heading of 359 and 1 is north.
  BOOST_TEST(std::fabs(x) < 1e-9);
  BOOST_TEST(y == 2.0, tt::tolerance(1e-9));
  m.params().drift_x = 0.5;
  m.nextPosition(2.0, VehicleState{10, 10, 90, 1, 0}, 2, 90, x, y);
  BOOST_TEST(x == 10 + 2 * 2 + 0.5 * 2, tt::tolerance(1e-9));
  BOOST_TEST(y == 10.0, tt::tolerance(1e-9));
}

// Depth, as the original's Delta log has it (max_depth_rate 5, max_depth_rate_speed 2,
// buoyancy 0.025): its first step with elevator 13 at a driven 1.145 m/s sinks at 0.497
// m/s, pitches the nose 0.449 rad down and goes 0.048 m deeper in 0.101 s.
BOOST_AUTO_TEST_CASE(elevator_accelerates_the_sinking) {
  MarineSimModel m;
  m.params().max_depth_rate = 5;
  m.params().max_depth_rate_speed = 2;
  VehicleState next;
  m.nextDepth(0.1011, VehicleState{}, 1.1453, {26, -14, 13}, next);
  BOOST_TEST(next.sink_rate == 0.4973, tt::tolerance(1e-3));
  BOOST_TEST(next.pitch == -0.449, tt::tolerance(1e-3));
  BOOST_TEST(next.depth == 0.0477, tt::tolerance(1e-2));
  // The opposite elevator brings the sinking back: alternating +-13, the depth still grows.
  VehicleState after;
  m.nextDepth(0.1011, next, 1.1453, {26, -14, -13}, after);
  BOOST_TEST(std::fabs(after.sink_rate) < 1e-9);
  BOOST_TEST(after.depth == next.depth - 0.025 * 0.1011, tt::tolerance(1e-9));
  // Stopped, nothing but buoyancy moves the vehicle, and it floats no higher than 0.
  m.nextDepth(100, VehicleState{0, 0, 0, 0, 1}, 0, {0, 0, 13}, after);
  BOOST_TEST(after.depth == 0.0);
  BOOST_TEST(after.pitch == 0.0);
}

// Sinking faster than the vehicle moves: no pitch, and the sinking starts over (the
// original's Delta log at the end, thrust 0 and the elevator left at 13).
BOOST_AUTO_TEST_CASE(sinking_past_the_speed_starts_over) {
  MarineSimModel m;
  m.params().max_depth_rate = 5;
  m.params().buoyancy_rate = 0;
  VehicleState prev;
  prev.depth = 6;
  prev.sink_rate = 1.0;
  VehicleState next;
  m.nextDepth(0.1, prev, 1.3, {0, 0, 13}, next);  // 1.0 + 0.52 > 1.3
  BOOST_TEST(next.pitch == 0.0);
  BOOST_TEST(next.sink_rate == 0.0);
  BOOST_TEST(next.depth > 6.15);  // this step still sank at the full rate
}

BOOST_AUTO_TEST_CASE(full_step_order) {
  MarineSimModel m = model(SimGeneration::Legacy);
  m.setState({0, -20, 180, 0, 0});
  m.propagate(1.0, {40, 0, 0});
  // Driven at 2, the mean speed 1 over the step, heading south.
  BOOST_TEST(m.state().speed == 1.0, tt::tolerance(1e-9));
  BOOST_TEST(m.state().y == -21.0, tt::tolerance(1e-9));
  BOOST_TEST(std::fabs(m.state().x) < 1e-9);
  m.propagate(-1, {40, 0, 0});  // ignored
  m.propagate(NAN, {40, 0, 0});
  BOOST_TEST(m.state().y == -21.0, tt::tolerance(1e-9));
  BOOST_TEST(m.speedOverGround() == 1.0, tt::tolerance(1e-9));
  BOOST_TEST(m.headingOverGround() == 180.0, tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(start_pose_forms) {
  auto s = parseVehiclePose("x=100, y=150, speed=0, heading=45, depth=0", VehicleState{});
  BOOST_REQUIRE(s);
  BOOST_TEST(s->x == 100.0);
  BOOST_TEST(s->heading == 45.0);
  auto r = parseVehiclePose("x=200, y=250, speed=0.4, heading=135, depth=10", *s);
  BOOST_REQUIRE(r);
  BOOST_TEST(r->speed == 0.4);
  BOOST_TEST(r->depth == 10.0);
  auto partial = parseVehiclePose("heading=-90", *s);
  BOOST_REQUIRE(partial);
  BOOST_TEST(partial->heading == 270.0);
  BOOST_TEST(partial->x == 100.0);
  // Bare numbers by position (x, y, heading, speed, depth), alone or after named fields as
  // the original's m2_berta writes its start_pos.
  auto bare = parseVehiclePose("10,20,90,1.5", VehicleState{});
  BOOST_REQUIRE(bare);
  BOOST_TEST(bare->y == 20.0);
  BOOST_TEST(bare->speed == 1.5);
  auto mixed = parseVehiclePose("x=180,y=0,heading=180, 0", VehicleState{});
  BOOST_REQUIRE(mixed);
  BOOST_TEST(mixed->x == 180.0);
  BOOST_TEST(mixed->heading == 180.0);
  BOOST_TEST(mixed->speed == 0.0);
  BOOST_TEST(!parseVehiclePose("1,2,3,4,5,6", *s));  // a sixth field has no position
  BOOST_TEST(!parseVehiclePose("x=1, warp=3", *s));
  BOOST_TEST(!parseVehiclePose("x=abc", *s));
  BOOST_TEST(!parseVehiclePose("", *s));
}
