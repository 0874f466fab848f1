#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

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

// efficiency_measure, as the original reports it: a leg runs from one arrival to the next;
// each efficiency is the straight line (or its time at the configured speed) over what the
// leg actually took.
BOOST_AUTO_TEST_CASE(leg_efficiency_from_arrival_to_arrival) {
  LegEfficiency e;
  BOOST_CHECK(!e.arrival(0, 10, 100, 10, 2));  // the first arrival only starts a leg
  // Second arrival at (0,30): 20 m straight, 25 m travelled, in 20 s; 20 m at 2 m/s = 10 s.
  auto r = e.arrival(0, 30, 120, 25, 2);
  BOOST_REQUIRE(r);
  BOOST_CHECK_CLOSE(r->leg.linear_dist, 20, 1e-9);
  BOOST_CHECK_CLOSE(r->leg.odo_dist, 25, 1e-9);
  BOOST_CHECK_CLOSE(r->leg.linear_time, 10, 1e-9);
  BOOST_CHECK_CLOSE(r->leg.odo_time, 20, 1e-9);
  BOOST_CHECK_CLOSE(r->leg.effDist(), 0.8, 1e-9);
  BOOST_CHECK_CLOSE(r->leg.effTime(), 0.5, 1e-9);
  // Third at (30,30): 30 m straight, 30 travelled, in 15 s. Totals add the legs.
  r = e.arrival(30, 30, 135, 30, 2);
  BOOST_REQUIRE(r);
  BOOST_CHECK_CLOSE(r->leg.effDist(), 1, 1e-9);
  BOOST_CHECK_CLOSE(r->all.linear_dist, 50, 1e-9);
  BOOST_CHECK_CLOSE(r->all.odo_dist, 55, 1e-9);
  BOOST_CHECK_CLOSE(r->all.effDist(), 50.0 / 55, 1e-9);
  BOOST_CHECK_CLOSE(r->all.effTime(), 25.0 / 35, 1e-9);
}

// The summary string's form, from the original's Alpha log (WPT_EFF_SUMM_LEG at 183.4 s).
BOOST_AUTO_TEST_CASE(leg_efficiency_summary_text) {
  LegEfficiency::Measure m;
  m.linear_dist = 117.617;
  m.odo_dist = 121.98;
  m.linear_time = 117.617 / 3;
  m.odo_time = 105.764;
  BOOST_CHECK_EQUAL(m.summary(),
                    "linear_dist=117.6, odo_dist=122, efficiency_dist=0.964, linear_time=39.2, "
                    "odo_time=105.8, efficiency_time=0.371");
}

BOOST_AUTO_TEST_CASE(leg_efficiency_restarts_after_an_abandoned_leg) {
  LegEfficiency e;
  e.arrival(0, 0, 0, 0, 1);
  e.abandonLeg();  // the behavior went idle; the vehicle is moved elsewhere meanwhile
  BOOST_CHECK(!e.arrival(50, 50, 60, 80, 1));
  const auto r = e.arrival(50, 56, 66, 6, 1);
  BOOST_REQUIRE(r);
  BOOST_CHECK_CLOSE(r->all.odo_dist, 6, 1e-9);  // nothing measured before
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

BOOST_AUTO_TEST_CASE(waypoint_posts_efficiency_from_the_second_arrival) {
  WaypointHelm h(" points = 0,10:10,10:10,0\n efficiency_measure = all\n");
  BOOST_REQUIRE(h.problems().empty());
  BOOST_CHECK(h.stepAt(0, 0, "WPT_EFF").empty());
  BOOST_CHECK(h.stepAt(0, 5, "WPT_EFF").empty());
  BOOST_CHECK(h.stepAt(0, 9.5, "WPT_EFF").empty());  // reached (0,10): a leg starts here
  // The next leg wanders north of the line, then reaches (10,10) at (9.5,10), 2 s later.
  BOOST_CHECK(h.stepAt(5, 13.5, "WPT_EFF").empty());
  auto leg = h.stepAt(9.5, 10, "WPT_EFF");
  BOOST_REQUIRE_EQUAL(leg.size(), 6u);
  const double travelled = std::hypot(5, 4) + std::hypot(4.5, 3.5);
  const double straight = std::hypot(9.5, 0.5);
  BOOST_CHECK_CLOSE(leg["WPT_EFF_DIST_LEG"], straight / travelled, 1e-3);
  BOOST_CHECK_CLOSE(leg["WPT_EFF_TIME_LEG"], straight / 2 / 2, 1e-3);  // speed 2, 2 s
  BOOST_CHECK_CLOSE(leg["WPT_EFF_DIST_ALL"], straight / travelled, 1e-3);
  BOOST_CHECK_CLOSE(leg["WPT_EFF_TIME_ALL"], straight / 2 / 2, 1e-3);
  BOOST_CHECK(leg.count("WPT_EFF_SUMM_LEG") && leg.count("WPT_EFF_SUMM_ALL"));
}

// The summaries name the vehicle and the behavior, as the original's do.
BOOST_AUTO_TEST_CASE(waypoint_efficiency_summary_names_vehicle_and_behavior) {
  PluginHelm h(
      "Behavior = BHV_Waypoint\n{\n name = wpt\n speed = 2\n capture_radius = 1\n"
      " points = 0,10:0,20\n efficiency_measure = all\n}\n");
  h.stepAt(0, 0);
  h.stepAt(0, 9.5);
  const auto r = h.stepAt(0, 19.5);
  BOOST_CHECK_EQUAL(lastPost(r, "WPT_EFF_SUMM_LEG"),
                    "vname=alpha, bhv_name=wpt, linear_dist=10, odo_dist=10, efficiency_dist=1, "
                    "linear_time=5, odo_time=1, efficiency_time=5");
}

BOOST_AUTO_TEST_CASE(waypoint_efficiency_is_off_by_default_and_follows_post_suffix) {
  WaypointHelm off(" point = 0,10\n");
  off.stepAt(0, 0, "WPT_EFF");
  BOOST_CHECK(off.stepAt(0, 9.5, "WPT_").count("WPT_STAT"));  // completed, posted its status
  off.stepAt(0, 0, "WPT_EFF");
  BOOST_CHECK(off.stepAt(0, 9.5, "WPT_EFF").empty());

  WaypointHelm suffixed(" points = 0,10:0,20\n efficiency_measure = ALL\n post_suffix = HENRY\n");
  suffixed.stepAt(0, 0, "WPT_EFF");
  suffixed.stepAt(0, 9.5, "WPT_EFF");
  auto posts = suffixed.stepAt(0, 19.5, "WPT_EFF");
  BOOST_CHECK(posts.count("WPT_EFF_DIST_LEG_HENRY"));
  BOOST_CHECK(posts.count("WPT_EFF_TIME_ALL_HENRY"));
  BOOST_CHECK(!posts.count("WPT_EFF_DIST_LEG"));
}

BOOST_AUTO_TEST_CASE(waypoint_efficiency_measure_values) {
  WaypointHelm bad(" point = 0,10\n efficiency_measure = sometimes\n");
  BOOST_REQUIRE_EQUAL(bad.problems().size(), 1u);
  BOOST_CHECK(bad.problems()[0].find("efficiency_measure") != std::string::npos);
  BOOST_CHECK(bad.problems()[0].find("expected off or all") != std::string::npos);
  WaypointHelm off(" point = 0,10\n efficiency_measure = off\n");
  BOOST_CHECK(off.problems().empty());
}

// The flag macros as the original's Alpha log shows them: $(X),$(Y) and $(PX),$(PY) are the
// waypoint just reached (before any, the first), $(NX),$(NY) the one headed for (after the
// last, the last), $(OSX),$(OSY) ownship, $[SPEED] the `speed` parameter even when the
// alternative speed drives; a repeated value is not posted again.
BOOST_AUTO_TEST_CASE(waypoint_flag_macros_as_the_original) {
  PluginHelm h(
      "Behavior = BHV_Waypoint\n{\n name = wpt\n speed = 3\n speed_alt = 1.2\n"
      " use_alt_speed = true\n capture_radius = 1\n slip_radius = 2\n points = 0,10:10,10\n"
      " wptflag = PREV=$(PX),$(PY)\n wptflag = NEXT=$(NX),$(NY)\n wptflag = TEST=$(X),$(Y)\n"
      " wptflag = OSPOS=$(OSX),$(OSY)\n wptflag_on_start = true\n"
      " endflag = SUMMARY=speed=$[SPEED]\n configflag = CRUISE_SPD = $[SPEED]\n}\n");
  BOOST_REQUIRE(h.problems().empty());
  h.mail("NAV_HEADING", 0.0);
  auto r = h.stepAt(0, 0.25);
  BOOST_CHECK((postsOf(r, "PREV") == std::vector<std::string>{"0,10"}));
  BOOST_CHECK((postsOf(r, "NEXT") == std::vector<std::string>{"0,10"}));
  BOOST_CHECK((postsOf(r, "TEST") == std::vector<std::string>{"0,10"}));
  BOOST_CHECK((postsOf(r, "OSPOS") == std::vector<std::string>{"0,0.25"}));
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_CLOSE(r.decision["speed"], 1.2, 1e-6);  // the alternative speed drives
  r = h.stepAt(0.5, 9.5);                             // (0,10) reached
  BOOST_CHECK(postsOf(r, "PREV").empty());            // still 0,10
  BOOST_CHECK(postsOf(r, "TEST").empty());
  BOOST_CHECK((postsOf(r, "NEXT") == std::vector<std::string>{"10,10"}));
  BOOST_CHECK((postsOf(r, "OSPOS") == std::vector<std::string>{"0.5,9.5"}));
  r = h.stepAt(9.5, 10.125);  // (10,10) reached: the route is complete
  BOOST_CHECK((postsOf(r, "PREV") == std::vector<std::string>{"10,10"}));
  BOOST_CHECK((postsOf(r, "TEST") == std::vector<std::string>{"10,10"}));
  BOOST_CHECK(postsOf(r, "NEXT").empty());  // after the last point: the last point
  BOOST_CHECK((postsOf(r, "OSPOS") == std::vector<std::string>{"9.5,10.125"}));
  BOOST_CHECK((postsOf(r, "SUMMARY") == std::vector<std::string>{"speed=3"}));
}

// A configflag whose value is a number once expanded is posted as a number, and of three
// activeflags on one variable only the last is posted (alpha.bhv's INFO flags: the
// original's log has INFO = BHV_Waypoint alone).
BOOST_AUTO_TEST_CASE(flag_values_and_flags_sharing_a_variable) {
  PluginHelm h(
      "Behavior = BHV_Waypoint\n{\n name = wpt\n speed = 3\n points = 0,10\n"
      " configflag = CRUISE_SPD = $[SPEED]\n activeflag = INFO=$[OWNSHIP]\n"
      " activeflag = INFO=$[BHVNAME]\n activeflag = INFO=$[BHVTYPE]\n}\n");
  BOOST_REQUIRE(h.problems().empty());
  h.mail("NAV_HEADING", 0.0);
  const auto r = h.stepAt(0, 0);
  BOOST_CHECK((postsOf(r, "INFO") == std::vector<std::string>{"BHV_Waypoint"}));
  bool numeric = false;
  for (const auto& p : r.posts)
    if (p.var == "CRUISE_SPD") numeric = !p.is_string && p.dval == 3;
  BOOST_CHECK(numeric);
}

// wpt_dist_to_prev / wpt_dist_to_next (alpha.bhv variants use them): each iteration, the
// distance from ownship to the leg's start and to the waypoint headed for. WPT_ODO is the
// distance travelled since the last arrival, and the status's ETA is at the present speed.
BOOST_AUTO_TEST_CASE(waypoint_distance_posts_odometer_and_eta) {
  PluginHelm h(
      "Behavior = BHV_Waypoint\n{\n name = wpt\n speed = 2\n capture_radius = 1\n"
      " points = 0,20:20,20\n wpt_dist_to_prev = SURVEY_DIST_TO_PREV\n"
      " wpt_dist_to_next = SURVEY_DIST_TO_NEXT\n}\n");
  BOOST_REQUIRE_MESSAGE(h.problems().empty(), h.problems().front());
  h.mail("NAV_HEADING", 0.0);
  auto r = h.stepAt(0, 0);
  BOOST_CHECK_EQUAL(lastPost(r, "SURVEY_DIST_TO_PREV"), "0");
  BOOST_CHECK_EQUAL(lastPost(r, "SURVEY_DIST_TO_NEXT"), "20");
  BOOST_CHECK_EQUAL(lastPost(r, "WPT_ODO"), "0");
  BOOST_CHECK(lastPost(r, "WPT_STAT").find(",dist=20,eta=inf") != std::string::npos);
  h.mail("NAV_SPEED", 2.0);
  r = h.stepAt(0, 6);
  BOOST_CHECK_EQUAL(lastPost(r, "SURVEY_DIST_TO_PREV"), "6");
  BOOST_CHECK_EQUAL(lastPost(r, "SURVEY_DIST_TO_NEXT"), "14");
  BOOST_CHECK_EQUAL(lastPost(r, "WPT_ODO"), "6");
  BOOST_CHECK(lastPost(r, "WPT_STAT").find(",dist=14,eta=7") != std::string::npos);
  r = h.stepAt(0, 19.5);  // (0,20) reached: the next leg starts at it
  BOOST_CHECK_EQUAL(lastPost(r, "WPT_ODO"), "0");
  BOOST_CHECK_CLOSE(std::atof(lastPost(r, "SURVEY_DIST_TO_PREV").c_str()), 0.5, 1e-6);
  BOOST_CHECK_CLOSE(std::atof(lastPost(r, "SURVEY_DIST_TO_NEXT").c_str()), std::hypot(20, 0.5),
                    1e-6);
}

// spawnx_flag (the Bo-Alpha and Berta missions' waypt_return): posted once, at the first
// iteration, idle or running, with ownship's position as $[OSX],$[OSY], as the original's
// Bo-Alpha log shows (RETURN_UPDATES = point=-10,-30 from abe's start).
BOOST_AUTO_TEST_CASE(spawnx_flag_posts_once_with_ownships_position) {
  PluginHelm h(
      "Behavior = BHV_Waypoint\n{\n name = waypt_return\n condition = RETURN = true\n"
      " updates = RETURN_UPDATES\n spawnx_flag = RETURN_UPDATES=point=$[OSX],$[OSY]\n"
      " point = 0,0\n}\n");
  BOOST_REQUIRE_MESSAGE(h.problems().empty(), h.problems().front());
  auto r = h.stepAt(-10, -30);
  BOOST_CHECK_EQUAL(lastPost(r, "RETURN_UPDATES"), "point=-10,-30");
  r = h.stepAt(-12, -30);
  BOOST_CHECK(postsOf(r, "RETURN_UPDATES").empty());
}
