#include <boost/test/unit_test.hpp>

#include "AscentProfile.h"
#include "SurfaceCycle.h"

namespace {

SurfaceCycle cycle(double period, double max_at_surface, double surface_depth) {
  SurfaceCycle c;
  c.setPeriod(period);
  c.setMaxTimeAtSurface(max_at_surface);
  c.setSurfaceDepth(surface_depth);
  return c;
}

}  // namespace

BOOST_AUTO_TEST_CASE(waits_one_period_then_ascends) {
  SurfaceCycle c = cycle(120, 60, 0.5);
  BOOST_CHECK(c.update(100, true, 50.0, false) == SurfaceMode::Waiting);
  BOOST_CHECK_EQUAL(c.pendingSecs(100), 120);
  BOOST_CHECK(c.update(219.5, true, 50.0, false) == SurfaceMode::Waiting);
  BOOST_CHECK_EQUAL(c.pendingSecs(219.5), 0.5);
  BOOST_CHECK(!c.ascentBegan());
  BOOST_CHECK(c.update(220, true, 50.0, false) == SurfaceMode::Ascending);
  BOOST_CHECK(c.ascentBegan());
  BOOST_CHECK_EQUAL(c.pendingSecs(220), 0);
  BOOST_CHECK(c.update(221, true, 49.0, false) == SurfaceMode::Ascending);
  BOOST_CHECK(!c.ascentBegan());  // only the entry plans the ascent
  BOOST_CHECK_EQUAL(surfaceModeName(c.mode()), "ASCENDING");
}

// The clock runs while the conditions fail; an expired clock then waits blocked, and an
// ascent interrupted by the conditions goes back to blocked.
BOOST_AUTO_TEST_CASE(blocked_while_conditions_fail) {
  SurfaceCycle c = cycle(10, 60, 0);
  c.update(0, false, 30.0, false);
  BOOST_CHECK(c.update(9, false, 30.0, false) == SurfaceMode::Waiting);
  BOOST_CHECK(c.update(10, false, 30.0, false) == SurfaceMode::AscendingBlocked);
  BOOST_CHECK_EQUAL(surfaceModeName(c.mode()), "ASCENDING_BLOCKED");
  BOOST_CHECK(c.update(50, false, 30.0, false) == SurfaceMode::AscendingBlocked);
  BOOST_CHECK(c.update(51, true, 30.0, false) == SurfaceMode::Ascending);
  BOOST_CHECK(c.update(52, false, 20.0, false) == SurfaceMode::AscendingBlocked);
  BOOST_CHECK(c.update(53, true, 20.0, false) == SurfaceMode::Ascending);
  BOOST_CHECK(c.ascentBegan());  // a new ascent from the new depth
}

BOOST_AUTO_TEST_CASE(mark_at_surface_restarts_the_period) {
  SurfaceCycle c = cycle(10, 60, 0.5);
  c.update(0, true, 20.0, false);
  c.update(10, true, 20.0, false);
  BOOST_CHECK(c.update(11, true, 0.6, false) == SurfaceMode::Ascending);
  BOOST_CHECK(c.update(12, true, 0.5, false) == SurfaceMode::AtSurface);
  BOOST_CHECK_EQUAL(surfaceModeName(c.mode()), "AT_SURFACE");
  BOOST_CHECK_CLOSE(c.secsAtSurface(15.4), 3.4, 1e-9);
  BOOST_CHECK(c.update(16, true, 0.0, true) == SurfaceMode::Waiting);
  BOOST_CHECK_EQUAL(c.secsAtSurface(16), 0);
  BOOST_CHECK_EQUAL(c.pendingSecs(16), 10);
  BOOST_CHECK(c.update(25, true, 5.0, false) == SurfaceMode::Waiting);
  BOOST_CHECK(c.update(26, true, 5.0, false) == SurfaceMode::Ascending);
}

// Marks while waiting or ascending are not the awaited event.
BOOST_AUTO_TEST_CASE(marks_away_from_the_surface_are_ignored) {
  SurfaceCycle c = cycle(10, 60, 0);
  c.update(0, true, 20.0, true);
  BOOST_CHECK(c.update(5, true, 20.0, true) == SurfaceMode::Waiting);
  BOOST_CHECK_EQUAL(c.pendingSecs(5), 5);  // not restarted by the mark
  BOOST_CHECK(c.update(10, true, 20.0, true) == SurfaceMode::Ascending);
  BOOST_CHECK(c.update(11, true, 0.0, true) == SurfaceMode::AtSurface);
  BOOST_CHECK(c.update(12, true, 0.0, false) == SurfaceMode::AtSurface);
  // Without a known depth the surface is never assumed.
  SurfaceCycle d = cycle(0, 60, 0);
  BOOST_CHECK(d.update(0, true, std::nullopt, false) == SurfaceMode::Ascending);
  BOOST_CHECK(d.update(1, true, std::nullopt, false) == SurfaceMode::Ascending);
}

BOOST_AUTO_TEST_CASE(gives_up_after_max_time_at_surface) {
  SurfaceCycle c = cycle(10, 60, 0);
  c.update(0, true, 0.0, false);
  BOOST_CHECK(c.update(10, true, 0.0, false) == SurfaceMode::AtSurface);
  BOOST_CHECK(c.update(69, false, 0.0, false) == SurfaceMode::AtSurface);
  BOOST_CHECK(c.update(70, true, 0.0, false) == SurfaceMode::Waiting);
  BOOST_CHECK_EQUAL(c.pendingSecs(70), 10);
}

BOOST_AUTO_TEST_CASE(ascent_grades) {
  BOOST_CHECK(parseAscentGrade(" FullSpeed ") == AscentGrade::FullSpeed);
  BOOST_CHECK(parseAscentGrade("LINEAR") == AscentGrade::Linear);
  BOOST_CHECK(parseAscentGrade("quadratic") == AscentGrade::Quadratic);
  BOOST_CHECK(parseAscentGrade("Quasi") == AscentGrade::Quasi);
  BOOST_CHECK(!parseAscentGrade("steep"));

  AscentProfile p{AscentGrade::FullSpeed, 2.0, 20.0, 4.0};
  BOOST_CHECK_EQUAL(p.speedAt(20), 2.0);
  BOOST_CHECK_EQUAL(p.speedAt(4.1), 2.0);
  BOOST_CHECK_EQUAL(p.speedAt(4.0), 0.0);
  p.grade = AscentGrade::Linear;
  BOOST_CHECK_CLOSE(p.speedAt(20), 2.0, 1e-9);
  BOOST_CHECK_CLOSE(p.speedAt(12), 1.0, 1e-9);
  BOOST_CHECK_EQUAL(p.speedAt(3), 0.0);
  BOOST_CHECK_CLOSE(p.speedAt(25), 2.0, 1e-9);  // below the start: never above start speed
  p.grade = AscentGrade::Quadratic;
  BOOST_CHECK_CLOSE(p.speedAt(12), 0.5, 1e-9);
  p.grade = AscentGrade::Quasi;
  const double quasi = p.speedAt(12);
  BOOST_CHECK(quasi > 0.5 && quasi < 1.0);
  // An ascent that begins above zero_speed_depth keeps its speed until it gets there.
  AscentProfile shallow{AscentGrade::Linear, 1.5, 3.0, 4.0};
  BOOST_CHECK_EQUAL(shallow.speedAt(5), 1.5);
}
