#define BOOST_TEST_MODULE waypoint_engine
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdlib>
#include <map>

#include "LegEfficiency.h"
#include "PluginHelm.h"
#include "TrackLine.h"
#include "WaypointEngine.h"
#include "XYFormatUtils.h"

using Status = WaypointEngine::Status;

namespace {

WaypointEngine engineFor(const std::string& points) {
  WaypointEngine e;
  e.setSegList(string_to_seglist(points));
  return e;
}

}  // namespace

BOOST_AUTO_TEST_CASE(capture_radius_is_strict) {
  auto e = engineFor("0,10:0,20");
  e.setCaptureRadius(3);
  e.setSlipRadius(0);
  BOOST_CHECK(e.setNextWaypoint(0, 7) == Status::InTransit);  // exactly 3 m: not yet
  BOOST_CHECK(e.setNextWaypoint(0, 7.5) == Status::Advanced);
  BOOST_CHECK_EQUAL(e.getCurrIndex(), 1u);
  BOOST_CHECK_EQUAL(e.getCaptureHits(), 1u);
  BOOST_CHECK(e.setNextWaypoint(0, 19) == Status::Completed);
  BOOST_CHECK_EQUAL(e.getCycles(), 1u);
}

BOOST_AUTO_TEST_CASE(slip_radius_counts_non_monotonic_arrival) {
  auto e = engineFor("0,10");
  e.setCaptureRadius(3);
  e.setSlipRadius(15);
  BOOST_CHECK(e.setNextWaypoint(5, 0) == Status::InTransit);   // 11.2 m
  BOOST_CHECK(e.setNextWaypoint(5, 10) == Status::InTransit);  // 5 m: closest so far
  BOOST_CHECK(e.setNextWaypoint(5, 12) == Status::Completed);  // 5.4 m: moving away
  BOOST_CHECK_EQUAL(e.getCaptureHits(), 0u);
  BOOST_CHECK_EQUAL(e.getTotalHits(), 1u);
  // Without a slip radius larger than the capture radius nothing slips.
  auto f = engineFor("0,10");
  f.setSlipRadius(2);
  f.setNextWaypoint(5, 10);
  BOOST_CHECK(f.setNextWaypoint(5, 12) == Status::InTransit);
}

BOOST_AUTO_TEST_CASE(capture_line_modes) {
  auto e = engineFor("0,10:0,20");
  e.setCaptureLine(WaypointEngine::CaptureLine::Absolute);
  e.setPrevPoint(0, 0);
  BOOST_CHECK(e.setNextWaypoint(0, 9.9) == Status::InTransit);   // radii disabled
  BOOST_CHECK(e.setNextWaypoint(40, 10.5) == Status::Advanced);  // past the line, far off
  auto f = engineFor("0,10");
  f.setCaptureLine(WaypointEngine::CaptureLine::On);
  f.setPrevPoint(0, 0);
  BOOST_CHECK(f.setNextWaypoint(0, 8) == Status::Completed);  // radius still counts
}

// Guide §23.6: five points, order = reverse, repeat = 3: starts at (150,-40), four passes.
BOOST_AUTO_TEST_CASE(reverse_order_and_repeats) {
  WaypointEngine e;
  e.setReverse(true);
  e.setRepeat(3);
  e.setSegList(string_to_seglist("60,-40:60,-160:150,-160:180,-100:150,-40"));
  BOOST_CHECK_EQUAL(e.getPoint().x(), 150);
  BOOST_CHECK_EQUAL(e.getPoint().y(), -40);
  int cycled = 0;
  Status s = Status::InTransit;
  for (int visit = 0; visit < 40 && s != Status::Completed; ++visit) {
    const XYPoint p = e.getPoint();
    s = e.setNextWaypoint(p.x(), p.y());
    if (s == Status::Cycled) ++cycled;
  }
  BOOST_CHECK(s == Status::Completed);
  BOOST_CHECK_EQUAL(cycled, 3);
  BOOST_CHECK_EQUAL(e.getCycles(), 4u);
  e.reset();
  BOOST_CHECK_EQUAL(e.getCurrIndex(), 0u);
  BOOST_CHECK_EQUAL(e.getCycles(), 0u);
}

BOOST_AUTO_TEST_CASE(toggle_reverses_each_cycle) {
  WaypointEngine e;
  e.setToggle(true);
  e.setRepeatForever(true);
  e.setSegList(string_to_seglist("0,0:10,0"));
  e.setNextWaypoint(0, 0);
  BOOST_CHECK(e.setNextWaypoint(10, 0) == Status::Cycled);
  BOOST_CHECK_EQUAL(e.getPoint().x(), 10);  // now visiting 10,0 then 0,0
}

BOOST_AUTO_TEST_CASE(empty_list) {
  WaypointEngine e;
  BOOST_CHECK(e.setNextWaypoint(0, 0) == Status::EmptySegList);
}

// Guide §23.8 worked example, and the lead_damper stretch.
BOOST_AUTO_TEST_CASE(track_line_point) {
  const XYPoint prev(0, 0);
  const XYPoint next(100, 0);
  XYPoint p = trackLinePoint(prev, next, 20, -10, 8, -1);
  BOOST_CHECK_CLOSE(p.x(), 28, 1e-9);
  BOOST_CHECK_SMALL(p.y(), 1e-9);
  p = trackLinePoint(prev, next, 95, -3, 8, -1);
  BOOST_CHECK_CLOSE(p.x(), 100, 1e-9);
  p = trackLinePoint(prev, next, 20, -0.5, 8, 1);  // 0.5 m off the line: lead 8 -> 16
  BOOST_CHECK_CLOSE(p.x(), 36, 1e-9);
  p = trackLinePoint(prev, next, 20, -5, 8, 1);  // outside the damper: plain lead
  BOOST_CHECK_CLOSE(p.x(), 28, 1e-9);
}

// efficiency_measure (guide §23.1): per leg, distance, time and straight-line / travelled.
BOOST_AUTO_TEST_CASE(leg_efficiency_straight_and_dogleg) {
  LegEfficiency e;
  e.startLeg(0, 0, 100);
  e.update(0, 5, 105);
  auto r = e.finishLeg(0, 10, 110);  // a straight leg
  BOOST_CHECK_CLOSE(r.leg_dist, 10, 1e-9);
  BOOST_CHECK_CLOSE(r.leg_time, 10, 1e-9);
  BOOST_CHECK_CLOSE(r.leg_eff, 100, 1e-9);
  // Next leg from (0,10): north 10 m, then east 10 m to (10,20): 20 travelled, 14.14 straight.
  e.update(0, 20, 120);
  r = e.finishLeg(10, 20, 130);
  BOOST_CHECK_CLOSE(r.leg_dist, 20, 1e-9);
  BOOST_CHECK_CLOSE(r.leg_time, 20, 1e-9);
  BOOST_CHECK_CLOSE(r.leg_eff, 100 * std::sqrt(200.0) / 20, 1e-9);
  BOOST_CHECK_CLOSE(r.all_dist, 30, 1e-9);
  BOOST_CHECK_CLOSE(r.all_time, 30, 1e-9);
  BOOST_CHECK_CLOSE(r.all_eff, 100 * (10 + std::sqrt(200.0)) / 30, 1e-9);
}

BOOST_AUTO_TEST_CASE(leg_efficiency_skips_travel_while_abandoned) {
  LegEfficiency e;
  e.startLeg(0, 0, 0);
  e.update(0, 4, 4);
  e.abandonLeg();  // the behavior went idle; the vehicle is moved elsewhere meanwhile
  BOOST_CHECK(!e.legStarted());
  e.update(50, 50, 60);  // runs again: the leg starts here
  BOOST_CHECK(e.legStarted());
  const auto r = e.finishLeg(50, 56, 66);
  BOOST_CHECK_CLOSE(r.leg_dist, 6, 1e-9);
  BOOST_CHECK_CLOSE(r.leg_time, 6, 1e-9);
  BOOST_CHECK_CLOSE(r.all_dist, 6, 1e-9);  // nothing finished before
  // Arrival where the leg started: nothing wasted.
  BOOST_CHECK_CLOSE(e.finishLeg(50, 56, 67).leg_eff, 100, 1e-9);
}

namespace {

// BHV_Waypoint in a helm over course x speed, with the given extra parameters.
struct WaypointHelm : PluginHelm {
  explicit WaypointHelm(const std::string& params)
      : PluginHelm(
            "Behavior = BHV_Waypoint\n{\n name = wpt\n speed = 2\n capture_radius = 1\n"
            " slip_radius = 2\n" +
                params + "}\n",
            courseSpeedDomain(21)) {}
  // Ownship at (x, y), then one iteration a second later; the posts whose names start
  // with `prefix`, by variable.
  std::map<std::string, double> stepAt(double x, double y, const std::string& prefix) {
    mail("NAV_HEADING", 0.0);
    std::map<std::string, double> out;
    for (const auto& p : PluginHelm::stepAt(x, y).posts)
      if (p.var.rfind(prefix, 0) == 0) out[p.var] = std::atof(p.valueText().c_str());
    return out;
  }
};

}  // namespace

BOOST_AUTO_TEST_CASE(waypoint_posts_efficiency_at_each_arrival) {
  WaypointHelm h(" points = 0,10:10,10\n efficiency_measure = all\n");
  BOOST_REQUIRE(h.problems().empty());
  BOOST_CHECK(h.stepAt(0, 0, "WPT_EFF").empty());  // the first leg starts here
  BOOST_CHECK(h.stepAt(0, 5, "WPT_EFF").empty());
  auto leg1 = h.stepAt(0, 9.5, "WPT_EFF");  // reached (0,10): 9.5 m straight in 2 s
  BOOST_REQUIRE_EQUAL(leg1.size(), 6u);
  BOOST_CHECK_CLOSE(leg1["WPT_EFF_DIST_LEG"], 9.5, 1e-6);
  BOOST_CHECK_CLOSE(leg1["WPT_EFF_TIME_LEG"], 2, 1e-6);
  BOOST_CHECK_CLOSE(leg1["WPT_EFFICIENCY_LEG"], 100, 1e-6);
  // The second leg from (0,9.5) wanders: north of the line, then to (10,10).
  BOOST_CHECK(h.stepAt(5, 13.5, "WPT_EFF").empty());
  auto leg2 = h.stepAt(9.5, 10, "WPT_EFF");
  BOOST_REQUIRE_EQUAL(leg2.size(), 6u);
  const double travelled = std::hypot(5, 4) + std::hypot(4.5, 3.5);
  const double straight = std::hypot(9.5, 0.5);
  BOOST_CHECK_CLOSE(leg2["WPT_EFF_DIST_LEG"], travelled, 1e-3);
  BOOST_CHECK_CLOSE(leg2["WPT_EFF_TIME_LEG"], 2, 1e-6);
  BOOST_CHECK_CLOSE(leg2["WPT_EFFICIENCY_LEG"], 100 * straight / travelled, 1e-3);
  BOOST_CHECK_CLOSE(leg2["WPT_EFF_DIST_ALL"], 9.5 + travelled, 1e-3);
  BOOST_CHECK_CLOSE(leg2["WPT_EFF_TIME_ALL"], 4, 1e-6);
  BOOST_CHECK_CLOSE(leg2["WPT_EFFICIENCY_SUM"], 100 * (9.5 + straight) / (9.5 + travelled), 1e-3);
  BOOST_CHECK(leg2["WPT_EFFICIENCY_SUM"] < 100);
}

BOOST_AUTO_TEST_CASE(waypoint_efficiency_is_off_by_default_and_follows_post_suffix) {
  WaypointHelm off(" point = 0,10\n");
  off.stepAt(0, 0, "WPT_EFF");
  BOOST_CHECK(off.stepAt(0, 9.5, "WPT_").count("WPT_STAT"));  // completed, posted its status
  off.stepAt(0, 0, "WPT_EFF");
  BOOST_CHECK(off.stepAt(0, 9.5, "WPT_EFF").empty());

  WaypointHelm suffixed(" point = 0,10\n efficiency_measure = ALL\n post_suffix = HENRY\n");
  suffixed.stepAt(0, 0, "WPT_EFF");
  auto posts = suffixed.stepAt(0, 9.5, "WPT_EFF");
  BOOST_CHECK(posts.count("WPT_EFFICIENCY_LEG_HENRY"));
  BOOST_CHECK(posts.count("WPT_EFF_TIME_ALL_HENRY"));
  BOOST_CHECK(!posts.count("WPT_EFFICIENCY_LEG"));
}

BOOST_AUTO_TEST_CASE(waypoint_efficiency_measure_values) {
  WaypointHelm bad(" point = 0,10\n efficiency_measure = sometimes\n");
  BOOST_REQUIRE_EQUAL(bad.problems().size(), 1u);
  BOOST_CHECK(bad.problems()[0].find("efficiency_measure") != std::string::npos);
  BOOST_CHECK(bad.problems()[0].find("expected off or all") != std::string::npos);
  WaypointHelm off(" point = 0,10\n efficiency_measure = off\n");
  BOOST_CHECK(off.problems().empty());
}
