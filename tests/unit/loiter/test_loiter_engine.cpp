#include <boost/test/unit_test.hpp>
#include <cmath>
#include <vector>

#include "AngleUtils.h"
#include "LoiterEngine.h"
#include "XYFormatUtils.h"

namespace {

const char* kLima = "format=radial, x=0, y=-75, radius=40, pts=6, snap=1, label=Lima";

LoiterEngine engineFor(const std::string& poly, bool clockwise) {
  LoiterEngine e;
  e.setCaptureRadius(3);
  e.setSlipRadius(15);
  e.setClockwise(clockwise);
  e.setPolygon(string_to_poly(poly));
  BOOST_REQUIRE(!e.empty());
  return e;
}

// A vehicle that steers perfectly at the engine's target, `step` metres per update.
struct Sim {
  Sim(double x0, double y0) : x(x0), y(y0) {}
  double x, y;
  double step = 1.5;
  std::vector<unsigned int> visits;  // vertex targeted after each arrival, in order
  std::vector<std::string> modes;

  void fly(LoiterEngine& e, int updates) {
    for (int i = 0; i < updates; ++i) {
      const unsigned int before = e.getCaptureHits() + e.getNonmonoHits();
      e.update(x, y);
      if (e.getCaptureHits() + e.getNonmonoHits() != before) visits.push_back(e.getCurrVertex());
      if (modes.empty() || modes.back() != e.getMode()) modes.push_back(e.getMode());
      const XYPoint t = e.getTarget();
      const double d = std::hypot(t.x() - x, t.y() - y);
      const double f = d > step ? step / d : 1;
      x += f * (t.x() - x);
      y += f * (t.y() - y);
    }
  }
};

// The vertex's bearing from the centre; the engine numbers vertices in traversal order.
double bearingFromCenter(const LoiterEngine& e, unsigned int vertex) {
  const XYPolygon p = e.getTraversalPolygon();
  return relAng(p.get_centroid_x(), p.get_centroid_y(), p.get_vx(vertex), p.get_vy(vertex));
}

// Every step between consecutive visited vertices turns the same way about the centre.
void checkDirection(const LoiterEngine& e, const std::vector<unsigned int>& visits,
                    bool clockwise) {
  BOOST_REQUIRE_GE(visits.size(), 7u);  // more than one lap
  for (size_t i = 1; i < visits.size(); ++i) {
    const double turn =
        angle180(bearingFromCenter(e, visits[i]) - bearingFromCenter(e, visits[i - 1]));
    BOOST_CHECK_CLOSE(turn, clockwise ? 60 : -60, 1);  // hexagon: one vertex at a time
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(orbits_clockwise_and_counter_clockwise) {
  for (bool clockwise : {true, false}) {
    auto e = engineFor(kLima, clockwise);
    Sim sim(0, 0);
    sim.fly(e, 400);
    checkDirection(e, sim.visits, clockwise);
    BOOST_CHECK_EQUAL(e.getMode(), "stable");
    BOOST_CHECK(!e.inAcquireMode());
  }
}

BOOST_AUTO_TEST_CASE(external_acquisition_enters_on_the_tangent_side) {
  // From due north of the polygon, clockwise loitering keeps the polygon on the right, so
  // the entry is on its east side; counter-clockwise on its west side.
  for (bool clockwise : {true, false}) {
    auto e = engineFor(kLima, clockwise);
    e.update(0, 0);
    BOOST_CHECK_EQUAL(e.getMode(), "acquiring_external");
    BOOST_CHECK(e.inAcquireMode());
    BOOST_CHECK_CLOSE(e.getDistToPoly(), 75 - 40 * std::sqrt(3.0) / 2, 2);
    const double x = e.getTarget().x();
    BOOST_CHECK_MESSAGE(clockwise ? x > 1 : x < -1, "entry vertex x=" << x);
    // The first vertex reached is that entry vertex, and stable mode follows.
    const XYPoint entry = e.getTarget();
    Sim sim(0, 0);
    sim.fly(e, 200);
    BOOST_REQUIRE(!sim.visits.empty());
    BOOST_CHECK((sim.modes == std::vector<std::string>{"acquiring_external", "stable"}));
    const auto& p = e.getPolygon();
    const double prev = bearingFromCenter(e, sim.visits[0]) - (clockwise ? 60 : -60);
    BOOST_CHECK_CLOSE(
        angle360(prev),
        angle360(relAng(p.get_centroid_x(), p.get_centroid_y(), entry.x(), entry.y())), 1);
  }
}

BOOST_AUTO_TEST_CASE(internal_acquisition_spirals_outward) {
  auto e = engineFor(kLima, true);
  e.setAcquireDist(10);
  e.setSpiralFactor(98);
  Sim sim(2, -73);  // near the centre
  e.update(sim.x, sim.y);
  BOOST_CHECK_EQUAL(e.getMode(), "acquiring_internal");
  BOOST_CHECK_EQUAL(e.getDistToPoly(), 0);
  // Outward all the way through the internal zone (up to 10 m from the edges, whose
  // apothem is 34.6 m): the distance from the centre never shrinks.
  double radius = std::hypot(sim.x, sim.y + 75);
  for (int i = 0; i < 200 && e.inAcquireMode(); ++i) {
    sim.fly(e, 1);
    const double r = std::hypot(sim.x, sim.y + 75);
    if (radius < 24) BOOST_CHECK_GE(r, radius - 1e-6);
    radius = r;
  }
  BOOST_CHECK_EQUAL(e.getMode(), "stable");
  sim.visits.clear();
  sim.fly(e, 400);
  checkDirection(e, sim.visits, true);
}

BOOST_AUTO_TEST_CASE(spiral_factor_zero_heads_straight_out) {
  auto e = engineFor(kLima, true);
  e.setSpiralFactor(-2);  // clipped to 0
  e.update(0, -70);       // 5 m north of the centre
  // Straight out: one of the two northern vertices (y=-40), not one half a turn ahead.
  BOOST_CHECK_CLOSE(e.getTarget().y(), -40, 1e-6);
}

BOOST_AUTO_TEST_CASE(drift_off_the_polygon_is_recovered) {
  auto e = engineFor(kLima, true);
  Sim sim(0, 0);
  sim.fly(e, 200);
  BOOST_REQUIRE_EQUAL(e.getMode(), "stable");
  // A push of 60 m east (current, another behavior): recovering, not acquiring.
  sim.x += 60;
  sim.modes.clear();
  sim.fly(e, 200);
  BOOST_CHECK((sim.modes == std::vector<std::string>{"recovering_external", "stable"}));
  // Pushed into the middle: recovering from inside.
  sim.x = 0;
  sim.y = -75;
  sim.modes.clear();
  sim.fly(e, 200);
  BOOST_REQUIRE(!sim.modes.empty());
  BOOST_CHECK_EQUAL(sim.modes.front(), "recovering_internal");
  BOOST_CHECK_EQUAL(sim.modes.back(), "stable");
}

BOOST_AUTO_TEST_CASE(within_acquire_dist_stays_stable) {
  auto e = engineFor(kLima, true);
  e.setAcquireDist(10);
  Sim sim(0, 0);
  sim.fly(e, 200);
  BOOST_REQUIRE_EQUAL(e.getMode(), "stable");
  // 8 m outside the nearest edge: inside the acquire distance, still stable.
  const XYPoint t = e.getTarget();
  e.update(t.x() * 1.0, t.y() - 0);  // on the vertex itself
  const double cx = 0, cy = -75;
  const double dx = t.x() - cx, dy = t.y() - cy;
  const double len = std::hypot(dx, dy);
  e.update(t.x() + 8 * dx / len, t.y() + 8 * dy / len);
  BOOST_CHECK_EQUAL(e.getMode(), "stable");
  e.update(t.x() + 14 * dx / len, t.y() + 14 * dy / len);
  BOOST_CHECK_EQUAL(e.getMode(), "recovering_external");
}

BOOST_AUTO_TEST_CASE(recentering_moves_the_polygon_and_reacquires) {
  auto e = engineFor(kLima, true);
  Sim sim(0, 0);
  sim.fly(e, 200);
  BOOST_REQUIRE_EQUAL(e.getMode(), "stable");
  e.setCenter(0, 0);  // the guide's "75 meters North"
  const XYPolygon& p = e.getPolygon();
  BOOST_CHECK_SMALL(p.get_centroid_x(), 1e-6);
  BOOST_CHECK_SMALL(p.get_centroid_y(), 1e-6);
  BOOST_CHECK_EQUAL(p.size(), 6u);
  BOOST_CHECK(e.inAcquireMode());
  // The moved polygon equals the guide's re-stated one (§26.3.2).
  const XYPolygon same = string_to_poly("format=radial, x=0, y=0, radius=40, pts=6, snap=1");
  for (unsigned int i = 0; i < 6; ++i) {
    BOOST_CHECK_SMALL(p.get_vx(i) - same.get_vx(i), 1e-6);
    BOOST_CHECK_SMALL(p.get_vy(i) - same.get_vy(i), 1e-6);
  }
  e.update(sim.x, sim.y);
  BOOST_CHECK(e.getMode() == "acquiring_external" || e.getMode() == "acquiring_internal");
}

BOOST_AUTO_TEST_CASE(direction_change_reverses_the_orbit) {
  auto e = engineFor(kLima, true);
  Sim sim(0, 0);
  sim.fly(e, 300);
  e.setClockwise(false);
  BOOST_CHECK(e.inAcquireMode());
  sim.visits.clear();
  sim.fly(e, 400);
  checkDirection(e, sim.visits, false);
}

BOOST_AUTO_TEST_CASE(hits_count_capture_and_non_monotonic_arrivals) {
  auto e = engineFor(kLima, true);
  Sim sim(0, 0);
  sim.fly(e, 300);  // perfect steering: every arrival is a capture
  BOOST_CHECK_GE(e.getCaptureHits(), 7u);
  BOOST_CHECK_EQUAL(e.getNonmonoHits(), 0u);
  // A near miss: 5 m beside the target vertex, then moving away from it.
  const XYPoint t = e.getTarget();
  const unsigned int before = e.getCurrVertex();
  e.setCaptureRadius(3);
  e.update(t.x() + 5, t.y() + 0.5);
  e.update(t.x() + 5, t.y());
  e.update(t.x() + 5.5, t.y() - 1);
  BOOST_CHECK_EQUAL(e.getNonmonoHits(), 1u);
  BOOST_CHECK_NE(e.getCurrVertex(), before);
}

BOOST_AUTO_TEST_CASE(best_direction_follows_the_heading_about_the_centre) {
  const XYPolygon p = string_to_poly(kLima);
  // South of the polygon heading west sweeps clockwise about it, heading east counter.
  BOOST_CHECK(LoiterEngine::bestClockwise(p, 0, -150, 270));
  BOOST_CHECK(!LoiterEngine::bestClockwise(p, 0, -150, 90));
  // North of it, the other way round.
  BOOST_CHECK(LoiterEngine::bestClockwise(p, 0, 0, 90));
  BOOST_CHECK(!LoiterEngine::bestClockwise(p, 0, 0, 270));
}

BOOST_AUTO_TEST_CASE(guide_polygon_forms_are_the_same_polygon) {
  // §26.3.1: the vertex list and the radial format give the same hexagon; the older
  // "radial::" form (Listing 26.12, Delta) parses too.
  const XYPolygon a = string_to_poly("20,-40:40,-75:20,-110:-20,-110:-40,-75:-20,-40:label,Lima");
  const XYPolygon b = string_to_poly(kLima);
  BOOST_REQUIRE_EQUAL(a.size(), 6u);
  BOOST_REQUIRE_EQUAL(b.size(), 6u);
  BOOST_CHECK_EQUAL(a.get_label(), "Lima");
  BOOST_CHECK_EQUAL(b.get_label(), "Lima");
  for (unsigned int i = 0; i < 6; ++i) {
    const unsigned int j = b.closest_vertex(a.get_vx(i), a.get_vy(i));
    BOOST_CHECK_SMALL(std::hypot(a.get_vx(i) - b.get_vx(j), a.get_vy(i) - b.get_vy(j)), 1e-6);
  }
  const XYPolygon c =
      string_to_poly("radial:: x=20, y=-80, radius=20, pts=8, snap=1, label=DUDLEY_LOITER");
  BOOST_CHECK_EQUAL(c.size(), 8u);
  BOOST_CHECK_EQUAL(c.get_label(), "DUDLEY_LOITER");
  BOOST_CHECK_CLOSE(c.get_centroid_x(), 20, 1);
  BOOST_CHECK_EQUAL(string_to_poly("radial:: x=5,y=8,radius=20,pts=8").size(), 8u);
}
