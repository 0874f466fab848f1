#include <boost/test/unit_test.hpp>
#include <cmath>

#include "MarineSimModel.h"

namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(heading_formula_d1) {
  MarineSimModel m;
  m.params().turn_rate = 70;
  const double dt = 0.25;
  // dtheta_raw = 50 * 70/100 * 0.25 = 8.75, scaled by (1 + (|thrust|-50)/50).
  BOOST_TEST(m.nextHeading(dt, {100, 50, 0}) == 17.5, tt::tolerance(1e-9));
  BOOST_TEST(m.nextHeading(dt, {50, 50, 0}) == 8.75, tt::tolerance(1e-9));
  BOOST_TEST(m.nextHeading(dt, {0, 50, 0}) == 0.0);
  BOOST_TEST(m.nextHeading(dt, {-100, 50, 0}) == 360 - 17.5, tt::tolerance(1e-9));
  m.params().rotate_speed = 4;  // +1 degree over dt
  BOOST_TEST(m.nextHeading(dt, {50, 50, 0}) == 9.75, tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(speed_formula_d2_d3) {
  MarineSimModel m;
  m.params().max_acceleration = 0;  // unlimited
  m.params().turn_loss = 0.85;
  BOOST_TEST(m.nextSpeed(0.25, {50, 0, 0}) == 2.5, tt::tolerance(1e-9));
  BOOST_TEST(m.nextSpeed(0.25, {50, 100, 0}) == 0.375, tt::tolerance(1e-9));
  m.params().max_acceleration = 0.5;
  BOOST_TEST(m.nextSpeed(0.25, {50, 0, 0}) == 0.125, tt::tolerance(1e-9));
  m.setState({0, 0, 0, 2.0, 0});
  m.params().max_deceleration = 0.5;
  BOOST_TEST(m.nextSpeed(0.25, {0, 0, 0}) == 1.875, tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(position_uses_averages_d4) {
  MarineSimModel m;
  VehicleState prev{0, 0, 359, 2, 0};
  double x = 0, y = 0;
  m.nextPosition(1.0, prev, 2, 1, x, y);
  // Mean heading of 359 and 1 is north.
  BOOST_TEST(std::fabs(x) < 1e-9);
  BOOST_TEST(y == 2.0, tt::tolerance(1e-9));
  m.params().drift_x = 0.5;
  m.nextPosition(2.0, VehicleState{10, 10, 90, 1, 0}, 3, 90, x, y);
  BOOST_TEST(x == 10 + 2 * 2 + 0.5 * 2, tt::tolerance(1e-9));
  BOOST_TEST(y == 10.0, tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(depth_formula_d5) {
  MarineSimModel m;
  m.params().max_depth_rate = 0.5;
  m.params().max_depth_rate_speed = 2.0;
  m.params().buoyancy_rate = 0;
  VehicleState prev{0, 0, 0, 1, 10};
  // (1/2)^2 * 50/100 * 0.5 = 0.0625 m/s.
  BOOST_TEST(m.nextDepth(1.0, prev, 1, {0, 0, 50}) == 10.0625, tt::tolerance(1e-9));
  // Positive buoyancy floats up (see MarineSimModel.cpp on the guide's sign).
  m.params().buoyancy_rate = 0.025;
  BOOST_TEST(m.nextDepth(1.0, prev, 1, {0, 0, 50}) == 10.0375, tt::tolerance(1e-9));
  // Speed ratio and elevator are clipped to [-1,1]; depth never goes above the surface.
  BOOST_TEST(m.nextDepth(1.0, VehicleState{0, 0, 0, 8, 0}, 8, {0, 0, 300}) == 0.475,
             tt::tolerance(1e-9));
  BOOST_TEST(m.nextDepth(100.0, VehicleState{0, 0, 0, 0, 1}, 0, {0, 0, 0}) == 0.0);
}

BOOST_AUTO_TEST_CASE(full_step_order) {
  MarineSimModel m;
  ThrustMap tm;
  BOOST_REQUIRE(tm.setFromString("0:0, 20:1, 40:2, 60:3, 80:4, 100:5"));
  m.setThrustMap(tm);
  m.params().max_acceleration = 0;
  m.setState({0, -20, 180, 0, 0});
  m.propagate(1.0, {40, 0, 0});
  // Speed 2 at the end of the step, mean 1 over it, heading south.
  BOOST_TEST(m.state().speed == 2.0, tt::tolerance(1e-9));
  BOOST_TEST(m.state().y == -21.0, tt::tolerance(1e-9));
  BOOST_TEST(std::fabs(m.state().x) < 1e-9);
  m.propagate(-1, {40, 0, 0});  // ignored
  m.propagate(NAN, {40, 0, 0});
  BOOST_TEST(m.state().y == -21.0, tt::tolerance(1e-9));
  BOOST_TEST(m.speedOverGround() == 2.0, tt::tolerance(1e-9));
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
  BOOST_TEST(!parseVehiclePose("x=1, warp=3", *s));
  BOOST_TEST(!parseVehiclePose("x=abc", *s));
  BOOST_TEST(!parseVehiclePose("", *s));
}
