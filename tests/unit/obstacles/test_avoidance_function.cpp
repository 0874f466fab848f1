// The AvoidObstacle objective function around a known polygon: no candidate that would
// enter the obstacle within the allowable time rates above zero, the pieces agree with the
// exact utility everywhere, and a distant obstacle gives no function at all.
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <memory>

#include "AvoidanceFunction.h"
#include "GeomUtils.h"
#include "XYFormatUtils.h"

namespace {
IvPDomain courseSpeed() {
  IvPDomain d;
  d.addDomain("course", 0, 359, 360);
  d.addDomain("speed", 0, 4, 21);
  return d;
}

// ob_3 of Bo-Alpha, ownship 10 m west of it and the mission's buffers (3 and 7 m, 5 s).
AvoidanceModel boAlphaModel() {
  AvoidanceModel m;
  m.obstacle =
      string_to_poly("pts={59,-101:64,-105:64,-112:59,-116:53,-116:48,-112:48,-105:53,-101}");
  m.os_x = 38;
  m.os_y = -108.5;
  m.min_util_cpa = 3;
  m.max_util_cpa = 7;
  m.allowable_ttc = 5;
  return m;
}

double pieceValue(const IvPFunction& f, double course, double speed) {
  double v = -1;
  BOOST_REQUIRE(f.evalPoint({course, speed}, v));
  return v;
}
}  // namespace

BOOST_AUTO_TEST_CASE(no_course_into_the_polygon_within_the_allowable_time_rates_above_zero) {
  const AvoidanceModel m = boAlphaModel();
  const IvPDomain dom = courseSpeed();
  AvoidanceBuild b = buildAvoidanceFunction(dom, m);
  BOOST_REQUIRE_MESSAGE(b.function, b.error);
  std::unique_ptr<IvPFunction> f(b.function);
  std::string why;
  BOOST_TEST(f->getPDMap()->checkCoverage(why), why);
  int into = 0;
  for (int c = 0; c < 360; ++c) {
    for (int s = 0; s < 21; ++s) {
      const double speed = dom.getVal(1, s);
      double ex, ey;
      projectPoint(c, speed * m.allowable_ttc, m.os_x, m.os_y, ex, ey);
      if (!m.obstacle.seg_intercepts(m.os_x, m.os_y, ex, ey)) continue;
      ++into;
      BOOST_TEST(pieceValue(*f, c, speed) <= 0.5, "course " << c << " speed " << speed);
    }
  }
  BOOST_TEST(into > 100);  // the test did look at such candidates
  // Straight at it at full speed is worst; turning away or stopping is safe.
  BOOST_TEST(pieceValue(*f, 90, 4) <= 0.5);
  BOOST_TEST(pieceValue(*f, 270, 4) >= 99.5);
  BOOST_TEST(pieceValue(*f, 90, 0) >= 99.5);
}

BOOST_AUTO_TEST_CASE(pieces_agree_with_the_exact_utility) {
  const IvPDomain dom = courseSpeed();
  for (double y : {-108.5, -100.0, -125.0}) {
    AvoidanceModel m = boAlphaModel();
    m.os_y = y;
    AvoidanceBuild b = buildAvoidanceFunction(dom, m, 0.5);
    BOOST_REQUIRE(b.function);
    std::unique_ptr<IvPFunction> f(b.function);
    double worst = 0;
    const AvoidanceUtility utility(m);
    for (int c = 0; c < 360; ++c)
      for (int s = 0; s < 21; ++s) {
        const double exact = utility(c, dom.getVal(1, s));
        worst = std::max(worst, std::abs(pieceValue(*f, c, dom.getVal(1, s)) - exact));
      }
    BOOST_TEST(worst <= 1.5, "ownship y " << y);
    BOOST_TEST(f->size() < 600, "pieces " << f->size());
  }
}

BOOST_AUTO_TEST_CASE(utility_follows_the_cpa_ramp) {
  const AvoidanceModel m = boAlphaModel();
  // Due north from 10 m west of the obstacle: it passes 10 m clear: full utility.
  BOOST_TEST(avoidanceUtility(m, 0, 4) == 100);
  // East at 1 m/s: 5 m in 5 s, ending 5 m from the obstacle: halfway up the 3..7 ramp.
  BOOST_TEST(avoidanceUtility(m, 90, 1) == 50, boost::test_tools::tolerance(1e-9));
  // East at 2 m/s: ends at the obstacle.
  BOOST_TEST(avoidanceUtility(m, 90, 2) == 0);
}

BOOST_AUTO_TEST_CASE(an_obstacle_out_of_reach_gives_no_function) {
  AvoidanceModel m = boAlphaModel();
  m.os_x = -100;  // 148 m away, 20 m reachable in 5 s
  AvoidanceBuild b = buildAvoidanceFunction(courseSpeed(), m);
  BOOST_TEST(b.flat);
  BOOST_TEST(b.level == 100);  // every candidate clear
  BOOST_TEST(!b.function);
  BOOST_TEST(b.error.empty());
}

// Slowed to 0.2 m/s 5 m off the obstacle, heading at it: over 0.2 m/s x 5 s = 1 m the course
// straight at it keeps clear of the buffers; rated over at least the outer buffer's 7 m it
// does not, at any speed, while a course away does.
BOOST_AUTO_TEST_CASE(a_crawl_at_the_obstacle_is_rated_over_the_least_path) {
  AvoidanceModel m = boAlphaModel();
  m.os_x = 43;
  m.os_speed = 0.2;
  m.min_util_cpa = 1;
  BOOST_TEST(avoidanceUtility(m, 90, 0.2) == 50);  // the creep the Bo-Alpha vehicle took
  m.min_path = 7;
  BOOST_TEST(avoidanceUtility(m, 90, 0.2) == 0);
  BOOST_TEST(avoidanceUtility(m, 90, 0) == 0);
  BOOST_TEST(avoidanceUtility(m, 270, 0.2) > 60);  // its CPA is where it is now, 5 m
}

// Inside the buffers and facing the obstacle with a turn radius no turn clears: every
// candidate rates 0, which the build says (level 0) so that the behavior can rate by the
// polygon itself instead of saying nothing.
BOOST_AUTO_TEST_CASE(a_flat_function_says_what_every_candidate_rates) {
  AvoidanceModel m = boAlphaModel();
  m.os_x = 47;  // 1 m west of the polygon, heading east at it
  m.os_heading = 90;
  m.turn_radius = 5;
  m.os_speed = 1.2;
  m.min_path = 7;
  AvoidanceBuild b = buildAvoidanceFunction(courseSpeed(), m);
  BOOST_TEST(b.flat);
  BOOST_TEST(b.level == 0);
  BOOST_TEST(!b.function);
}

BOOST_AUTO_TEST_CASE(a_domain_without_course_and_speed_is_an_error) {
  IvPDomain d;
  d.addDomain("depth", 0, 100, 101);
  AvoidanceBuild b = buildAvoidanceFunction(d, boAlphaModel());
  BOOST_TEST(!b.function);
  BOOST_TEST(b.error == "the domain must be course and speed");
}

// The collision our Bo-Alpha run once had: ben 4.7 m east of ob_2 heading 165 (south), and
// the helm asked for 307 (north-west), clear in a straight line, reached by the autopilot
// turning right through west, into the obstacle. With the turn in the model that course
// rates low and the turn the other way (towards 60, east) rates well.
BOOST_AUTO_TEST_CASE(a_turn_through_the_obstacle_rates_low) {
  AvoidanceModel m;
  m.obstacle = string_to_poly("pts={82,-65:87,-70:87,-76:82,-81:76,-81:71,-76:71,-70:76,-65}");
  m.os_x = 90.4;
  m.os_y = -66.8;
  // The behavior's buffers there: min_util_cpa_dist 3, max_util_cpa_dist 7 drawn in to 1 m
  // short of ownship (4.72 m off).
  m.min_util_cpa = 3;
  m.max_util_cpa = 3.72;
  m.allowable_ttc = 5;
  m.os_speed = 1.3;
  AvoidanceModel straight = m;
  m.os_heading = 165;
  m.turn_radius = 5;
  BOOST_TEST(avoidanceUtility(straight, 307, 1.4) >= 95);  // the straight line is clear
  BOOST_TEST(avoidanceUtility(m, 307, 1.4) <= 5);
  BOOST_TEST(avoidanceUtility(m, 60, 1.4) >= 95);
  AvoidanceBuild b = buildAvoidanceFunction(courseSpeed(), m);
  BOOST_REQUIRE(b.function);
  std::unique_ptr<IvPFunction> f(b.function);
  BOOST_TEST(pieceValue(*f, 307, 1.4) <= 5);
  BOOST_TEST(pieceValue(*f, 60, 1.4) >= 95);
}

BOOST_AUTO_TEST_CASE(turning_pieces_agree_with_the_exact_utility) {
  const IvPDomain dom = courseSpeed();
  for (double heading : {90.0, 165.0, 300.0}) {
    AvoidanceModel m = boAlphaModel();
    m.os_heading = heading;
    m.turn_radius = 5;
    m.os_speed = 1.4;
    AvoidanceBuild b = buildAvoidanceFunction(dom, m, 0.5);
    BOOST_REQUIRE(b.function);
    std::unique_ptr<IvPFunction> f(b.function);
    // Built pieces sample the turn per degree, on the side of danger: above the exact value
    // by the fitting tolerance at most, below it by little.
    double over = 0, under = 0;
    const AvoidanceUtility utility(m);
    for (int c = 0; c < 360; ++c)
      for (int s = 0; s < 21; ++s) {
        const double err = pieceValue(*f, c, dom.getVal(1, s)) - utility(c, dom.getVal(1, s));
        over = std::max(over, err);
        under = std::min(under, err);
      }
    BOOST_TEST(over <= 1.5, "heading " << heading);
    BOOST_TEST(under >= -3, "heading " << heading);
    BOOST_TEST_MESSAGE("heading " << heading << ": pieces " << f->size() << ", error " << under
                                  << " .. " << over);
    BOOST_TEST(f->size() < 800, "pieces " << f->size());
  }
}
