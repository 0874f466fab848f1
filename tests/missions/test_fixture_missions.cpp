// The other classic example missions (guide ch. 6.4.3, 17, 18), run from the real fixture
// files of ../shared/fixtures/missions with only the viewer's Run line left out: pAntler
// overloads port, community and warp on its own copy, and the test plays the operator
// (the viewer's buttons are pokes). The verdict comes from the DB while it runs and from
// the .alog afterwards.
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "MissionHarness.h"

using namespace mission_test;

namespace {

// Index in `t` from `from` on of the first point within `radius` of `p`, or t.size().
size_t firstNear(const std::vector<Point>& t, size_t from, Point p, double radius) {
  for (size_t i = from; i < t.size(); ++i)
    if (dist(t[i], p) <= radius) return i;
  return t.size();
}

// The vehicle as the DB reports it, folded from NAV_* mail as it arrives.
struct NavWatch {
  Point pos;
  double depth = 0;
  double db_time = 0;
  bool have_pos = false;
  // Feeds one message; true if it moved the vehicle.
  bool take(const CMOOSMsg& m) {
    if (m.GetKey() == "NAV_X") pos.x = m.GetDouble();
    else if (m.GetKey() == "NAV_Y") pos.y = m.GetDouble(), have_pos = true;
    else if (m.GetKey() == "NAV_DEPTH") depth = m.GetDouble();
    else if (m.GetKey() == "DB_TIME") db_time = m.GetDouble();
    else return false;
    return m.GetKey() != "DB_TIME";
  }
  static void subscribe(moos::test::WireTestClient& c) {
    for (const char* v : {"NAV_X", "NAV_Y", "NAV_DEPTH", "DB_TIME"}) c.registerVar(v);
  }
};

}  // namespace

// Bravo (guide ch. 6.4.3): the five-point survey once, then home; the return behavior's
// end flags post RETURN = false and DEPLOY = false.
BOOST_AUTO_TEST_CASE(bravo) {
  FixtureRun run("s2_bravo", "20");
  run.deploy();
  BOOST_REQUIRE_MESSAGE(run.waitForValue("RETURN", "true", 120), "the survey never ended");
  BOOST_REQUIRE_MESSAGE(run.waitForValue("DEPLOY", "false", 60), "the vehicle never got home");
  const auto log = run.finish({"NAV_X", "NAV_Y", "BHV_ERROR"});
  noBehaviorErrors(log);
  const std::vector<Point> t = track(log);
  BOOST_REQUIRE(!t.empty());
  size_t at = 0;
  for (Point p : {Point{60, -40}, Point{60, -160}, Point{150, -160}, Point{180, -100},
                  Point{150, -40}}) {
    at = firstNear(t, at, p, 10.0);  // nm_radius
    BOOST_CHECK_MESSAGE(at < t.size(), "never within 10 m of " << p.x << "," << p.y);
  }
  BOOST_CHECK_MESSAGE(dist(t.back(), Point{0, 0}) <= 8.0,
                      "home at " << t.back().x << "," << t.back().y);
}

// Charlie (guide ch. 17): loiter around the hexagon at (0,-75), RETURN to (15,0), whose end
// flag STATION_KEEP = true hands over to station keeping at the arrival point.
BOOST_AUTO_TEST_CASE(charlie) {
  FixtureRun run("s3_charlie", "20");
  NavWatch nav;
  NavWatch::subscribe(*run.op);
  run.deploy();
  // One full turn around the loiter polygon's centre, on the polygon (radius 40).
  const Point centre{0, -75};
  double swept = 0, last_angle = 0;
  bool on_polygon = false;
  BOOST_REQUIRE_MESSAGE(waitFor(*run.op, [&](const CMOOSMsg& m) {
    if (!nav.take(m) || !nav.have_pos) return false;
    const double r = dist(nav.pos, centre);
    const double a = std::atan2(nav.pos.y - centre.y, nav.pos.x - centre.x);
    if (r < 25 || r > 55) {
      on_polygon = false;
      return false;
    }
    if (on_polygon) swept += std::remainder(a - last_angle, 2 * M_PI);
    on_polygon = true;
    last_angle = a;
    return std::fabs(swept) > 2 * M_PI;
  }, 150), "the vehicle never loitered a full turn around (0,-75); swept " << swept << " rad");
  poke(run.launched(), {"RETURN=true"});
  BOOST_REQUIRE_MESSAGE(run.waitForValue("STATION_KEEP", "true", 90),
                        "the return never ended in STATION_KEEP = true");
  // Station keeping: after 30 s to settle, the vehicle stays near the arrival point (15,0)
  // for the next minute (outer_radius 10, the return's capture radius 3). The original's own
  // run (fixture log s3_charlie) swings out to 16.1 m on its first turn back, so 18 m.
  double t0 = 0, worst = 0;
  BOOST_REQUIRE(waitFor(*run.op, [&](const CMOOSMsg& m) {
    nav.take(m);
    if (m.GetKey() != "DB_TIME" && m.GetKey() != "NAV_Y") return false;
    if (t0 == 0 && nav.db_time > 0) t0 = nav.db_time;
    if (t0 > 0 && nav.db_time > t0 + 30) worst = std::max(worst, dist(nav.pos, Point{15, 0}));
    return t0 > 0 && nav.db_time > t0 + 90;
  }, 60));
  BOOST_CHECK_MESSAGE(worst <= 18.0, "station keeping strayed " << worst << " m from (15,0)");
  noBehaviorErrors(run.finish({"BHV_ERROR"}));
}

// Delta (guide ch. 18): a UUV loitering under a 7 m depth ceiling, sent to survey the
// bow-tie pattern (SURVEY = true), then home (RETURN = true), whose end flag posts
// DEPLOY = false. (The fixture asks ConstantDepth for 50 m, whose utility is zero above
// 30 m, so under the ceiling every depth in 0-7 m ties; the ceiling is what is checked.)
BOOST_AUTO_TEST_CASE(delta) {
  FixtureRun run("s4_delta", "20");
  NavWatch nav;
  NavWatch::subscribe(*run.op);
  run.deploy();
  auto reach = [&](Point p, double radius, double timeout_s) {
    return waitFor(*run.op, [&](const CMOOSMsg& m) {
      return nav.take(m) && nav.have_pos && dist(nav.pos, p) <= radius;
    }, timeout_s);
  };
  BOOST_REQUIRE_MESSAGE(reach(Point{20, -80}, 25, 90), "the vehicle never reached the loiter");
  poke(run.launched(), {"SURVEY=true"});
  // The bow tie's first two corners, in order (capture radius 8).
  BOOST_REQUIRE_MESSAGE(reach(Point{70, -90}, 8, 90), "the survey never reached (70,-90)");
  BOOST_REQUIRE_MESSAGE(reach(Point{55, -90}, 8, 60), "the survey never reached (55,-90)");
  poke(run.launched(), {"RETURN=true"});
  BOOST_REQUIRE_MESSAGE(run.waitForValue("DEPLOY", "false", 120), "the vehicle never got home");
  const auto log = run.finish({"NAV_X", "NAV_Y", "NAV_DEPTH", "BHV_ERROR", "DEPLOY"});
  // The iteration in which the return completes still runs the two depth behaviors (DEPLOY
  // = false takes effect at the next), so the helm reports MissingDecVars:speed,course
  // once, as the original does in that situation (guide 18.7); errors before it count.
  double home_at = 1e300;
  for (const LogEntry& e : log)
    if (e.var == "DEPLOY" && e.val == "false" && e.time > 1) home_at = std::min(home_at, e.time);
  noBehaviorErrors(log, home_at);
  // Up to the return's end: then the helm stops deciding and the vehicle coasts down
  // (the original's sinks to 9.5 m, its elevator left at 13).
  double deepest = 0;
  for (const LogEntry& e : log)
    if (e.var == "NAV_DEPTH" && e.time < home_at) deepest = std::max(deepest, std::stod(e.val));
  BOOST_CHECK_MESSAGE(deepest <= 8.0, "the 7 m ceiling (tolerance 1) was passed: " << deepest);
  const std::vector<Point> t = track(log);
  BOOST_REQUIRE(!t.empty());
  BOOST_CHECK_MESSAGE(dist(t.back(), Point{0, 0}) <= 8.0,
                      "home at " << t.back().x << "," << t.back().y);
}
