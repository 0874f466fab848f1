#include <boost/test/unit_test.hpp>

#include "PassiveStationKeep.h"
#include "StationKeepSpeed.h"
#include "StationPoint.h"

using Mode = PassiveStationKeep::Mode;

BOOST_AUTO_TEST_CASE(speed_ramp_with_the_guide_defaults) {
  const StationKeepSpeed s;  // inner 4, outer 15, outer_speed 1.2, transit 2.5
  BOOST_CHECK_EQUAL(s.desiredSpeed(0), 0);
  BOOST_CHECK_EQUAL(s.desiredSpeed(4), 0);  // at the inner radius: on station
  BOOST_CHECK_CLOSE(s.desiredSpeed(9.5), 0.6, 1e-9);
  BOOST_CHECK_CLOSE(s.desiredSpeed(15), 1.2, 1e-9);
  BOOST_CHECK_CLOSE(s.desiredSpeed(15.01), 2.5, 1e-9);
  BOOST_CHECK_CLOSE(s.desiredSpeed(500), 2.5, 1e-9);
}

BOOST_AUTO_TEST_CASE(inner_beyond_outer_collapses_to_inner) {
  StationKeepSpeed s;
  s.inner_radius = 20;
  s.outer_radius = 10;
  BOOST_CHECK_EQUAL(s.desiredSpeed(19), 0);
  BOOST_CHECK_CLOSE(s.desiredSpeed(20.5), 2.5, 1e-9);  // no ramp left: transit at once
  s.reconcile();
  BOOST_CHECK_EQUAL(s.inner_radius, 20);
  BOOST_CHECK_EQUAL(s.outer_radius, 20);
}

BOOST_AUTO_TEST_CASE(transit_speed_raised_to_outer_speed) {
  StationKeepSpeed s;
  s.outer_speed = 3;
  s.transit_speed = 2;
  BOOST_CHECK_CLOSE(s.desiredSpeed(100), 3, 1e-9);
  s.reconcile();
  BOOST_CHECK_EQUAL(s.transit_speed, 3);
  // A transit speed above the outer speed stays.
  StationKeepSpeed t;
  t.reconcile();
  BOOST_CHECK_EQUAL(t.transit_speed, 2.5);
}

BOOST_AUTO_TEST_CASE(fixed_point_unset_present_position) {
  StationPoint p;
  p.activate();
  BOOST_CHECK(!p.update(0, 5, 5));  // nothing configured: STATION_POINT_NOT_SET
  p.setFixed(100, 250);
  auto pt = p.update(1, 5, 5);
  BOOST_REQUIRE(pt);
  BOOST_CHECK_EQUAL(pt->first, 100);
  BOOST_CHECK_EQUAL(pt->second, 250);
  p.requestPresentPosition();
  pt = p.update(2, 7, -3);
  BOOST_CHECK(pt && pt->first == 7 && pt->second == -3);
  pt = p.update(3, 50, 50);  // taken once, then fixed
  BOOST_CHECK(pt && pt->first == 7 && pt->second == -3);
}

BOOST_AUTO_TEST_CASE(center_activate_ignores_station_pt_and_swings) {
  StationPoint p;
  p.setFixed(100, 200);
  p.setCenterActivate(true);
  p.setSwingTime(10);
  p.activate();
  auto pt = p.update(100, 1, 1);
  BOOST_CHECK(pt && pt->first == 1 && pt->second == 1);
  pt = p.update(109, 9, 1);  // still swinging: the point drifts with the vehicle
  BOOST_CHECK(pt && pt->first == 9);
  pt = p.update(110, 10, 1);  // swing over: fixed where it last was
  BOOST_CHECK(pt && pt->first == 9);
  pt = p.update(130, 30, 1);
  BOOST_CHECK(pt && pt->first == 9);
  // Re-entering the running state takes the present position afresh.
  p.activate();
  pt = p.update(200, 40, 2);
  BOOST_CHECK(pt && pt->first == 40 && pt->second == 2);
  // Back to the fixed point when center activation is switched off.
  p.setCenterActivate(false);
  pt = p.update(201, 40, 2);
  BOOST_CHECK(pt && pt->first == 100 && pt->second == 200);
  // Switched on while running: the present position at once, with a new swing.
  p.setCenterActivate(true);
  pt = p.update(300, -5, -6);
  BOOST_CHECK(pt && pt->first == -5 && pt->second == -6);
  pt = p.update(305, -1, -6);
  BOOST_CHECK(pt && pt->first == -1);
}

BOOST_AUTO_TEST_CASE(swing_time_clipped_to_0_60) {
  StationPoint p;
  p.setSwingTime(75);
  BOOST_CHECK_EQUAL(p.swingTime(), 60);
  p.setSwingTime(-5);
  BOOST_CHECK_EQUAL(p.swingTime(), 0);
  // Zero swing: fixed at the first position.
  p.setCenterActivate(true);
  p.activate();
  p.update(0, 3, 4);
  auto pt = p.update(1, 8, 8);
  BOOST_CHECK(pt && pt->first == 3 && pt->second == 4);
}

BOOST_AUTO_TEST_CASE(passive_reaching_inner_hibernates_until_beyond_hibernation_radius) {
  PassiveStationKeep m;
  m.reset();
  BOOST_CHECK(m.update(0, 30, 4, 20) == Mode::SeekingStation);
  BOOST_CHECK(m.update(1, 10, 4, 20) == Mode::SeekingStation);
  BOOST_CHECK(m.update(2, 4, 4, 20) == Mode::Hibernating);   // inner radius reached
  BOOST_CHECK(m.update(3, 12, 4, 20) == Mode::Hibernating);  // drifting
  BOOST_CHECK(m.update(4, 20, 4, 20) == Mode::Hibernating);  // not yet beyond
  BOOST_CHECK(m.update(5, 20.5, 4, 20) == Mode::SeekingStation);
  BOOST_CHECK_EQUAL(PassiveStationKeep::modeName(Mode::SeekingStation), "SEEKING_STATION");
  BOOST_CHECK_EQUAL(PassiveStationKeep::modeName(Mode::Hibernating), "HIBERNATING");
}

BOOST_AUTO_TEST_CASE(stale_progress_after_initial_progress_hibernates) {
  PassiveStationKeep m;
  m.reset();
  double t = 0;
  // Opening range at first (pointed away): no stale verdict before initial progress.
  for (double r = 30; r <= 42; r += 1, t += 1)
    BOOST_CHECK(m.update(t, r, 4, 25) == Mode::SeekingStation);
  // Closing for over ten seconds: initial progress.
  for (double r = 42; r >= 26; r -= 1, t += 1)
    BOOST_CHECK(m.update(t, r, 4, 25) == Mode::SeekingStation);
  // Equilibrium: the range stops shrinking. Stale once ten seconds of history show no gain.
  Mode mode = Mode::SeekingStation;
  const double stalled_from = t;
  while (mode == Mode::SeekingStation && t < stalled_from + 30) mode = m.update(t++, 25, 4, 25);
  BOOST_CHECK(mode == Mode::Hibernating);
  BOOST_CHECK_CLOSE(t - 1 - stalled_from, 10, 1e-9);  // exactly ten seconds after the stall began
}

BOOST_AUTO_TEST_CASE(no_stale_verdict_without_initial_progress) {
  PassiveStationKeep m;
  m.reset();
  for (double t = 0; t < 40; t += 1)
    BOOST_CHECK(m.update(t, 30 + t, 4, 25) == Mode::SeekingStation);
}
