// BHV_StationKeep loaded as a plugin into a helm engine: the decisions and posts a user
// sees for the guide's ch. 35 configurations.
#include <boost/test/unit_test.hpp>
#include <memory>
#include <utility>

#include "PluginHelm.h"

namespace {

using Helm = PluginHelm;

// A StationKeep named sk at (0,0) with the extra parameter lines, configured cleanly.
std::unique_ptr<Helm> stationAtOrigin(const std::string& extra = "") {
  auto h = std::make_unique<Helm>(
      "Behavior = BHV_StationKeep\n{\n name = sk\n station_pt = 0,0\n" + extra + "}\n",
      courseSpeedDomain(), "charlie");
  for (const auto& p : h->problems()) BOOST_ERROR(p);
  return h;
}

}  // namespace

BOOST_AUTO_TEST_CASE(speed_falls_linearly_inside_the_outer_radius) {
  auto hp = stationAtOrigin(" updates = STATION_UPDATES\n");
  Helm& h = *hp;
  // 9.5 m south of the point with the defaults (4, 15, 1.2): 0.6 m/s, heading north.
  auto r = h.stepAt(0, -9.5);
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_CLOSE(r.decision["speed"], 0.6, 1e-6);
  BOOST_CHECK_EQUAL(r.decision["course"], 0);
  // The two circles, centred on the station point, with Listing 35.15's colors.
  const std::string inner = lastPost(r, "VIEW_POLYGON", "_inner");
  BOOST_CHECK(inner.find("label=charlie_sk_inner") != std::string::npos);
  BOOST_CHECK(inner.find("edge_color=light_blue") != std::string::npos);
  BOOST_CHECK(inner.find("vertex_color=red") != std::string::npos);
  BOOST_CHECK(isRingAround(inner, 0, 0, 4));
  BOOST_CHECK(isRingAround(lastPost(r, "VIEW_POLYGON", "_outer"), 0, 0, 15));
  // Beyond the outer radius, east of the point: transit speed 2.5, heading west.
  r = h.stepAt(40, 0);
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_CLOSE(r.decision["speed"], 2.5, 1e-6);
  BOOST_CHECK_EQUAL(r.decision["course"], 270);
  // Inside the inner radius: zero speed.
  r = h.stepAt(1, 2);
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_EQUAL(r.decision["speed"], 0);
  BOOST_CHECK(lastPost(r, "PSKEEP_MODE").empty());  // not in the passive mode
}

BOOST_AUTO_TEST_CASE(updates_move_the_station_point_and_switch_center_activate) {
  auto hp = stationAtOrigin(" updates = STATION_UPDATES\n");
  Helm& h = *hp;
  h.stepAt(0, -9.5);
  h.mail("STATION_UPDATES", "station_pt=45,-150 # center_activate=false");
  auto r = h.stepAt(45, -100);  // 50 m north of the new point
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_EQUAL(r.decision["course"], 180);
  BOOST_CHECK_CLOSE(r.decision["speed"], 2.5, 1e-6);
  // A bad value in an update is reported and changes nothing.
  h.mail("STATION_UPDATES", "inner_radius=-1");
  r = h.stepAt(45, -100);
  BOOST_CHECK_EQUAL(lastPost(r, "BHV_WARNING"),
                    "Faulty update for behavior: SK. Bad parameter(s): inner_radius.");
  BOOST_CHECK_CLOSE(r.decision["speed"], 2.5, 1e-6);
  // Switching center_activate on keeps station where the vehicle is now.
  h.mail("STATION_UPDATES", "center_activate=true");
  r = h.stepAt(45, -100);
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_EQUAL(r.decision["speed"], 0);
  r = h.stepAt(45, -80);
  BOOST_CHECK_EQUAL(r.decision["course"], 180);
}

// On station the course is left to others: a low-priority ConstantHeading decides it,
// while off station the station point's course wins.
BOOST_AUTO_TEST_CASE(no_heading_preference_on_station) {
  Helm h(
      "Behavior = BHV_StationKeep\n{\n name = sk\n station_pt = 0,0\n pwt = 100\n}\n"
      "Behavior = BHV_ConstantHeading\n{\n name = hdg\n heading = 123\n pwt = 10\n"
      " duration = no-time-limit\n}\n",
      courseSpeedDomain(), "charlie");
  for (const auto& p : h.problems()) BOOST_ERROR(p);
  auto r = h.stepAt(1, 1);
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_EQUAL(r.decision["course"], 123);
  BOOST_CHECK_EQUAL(r.decision["speed"], 0);
  r = h.stepAt(-30, 0);
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_EQUAL(r.decision["course"], 90);
  BOOST_CHECK_CLOSE(r.decision["speed"], 2.5, 1e-6);
}

BOOST_AUTO_TEST_CASE(present_position_update_fixes_the_point_once) {
  auto h = stationAtOrigin(" updates = STATION_UPDATES\n");
  h->stepAt(50, 50);
  h->mail("STATION_UPDATES", "station_pt=present_position");
  auto r = h->stepAt(-20, 7);
  BOOST_CHECK_EQUAL(r.decision["speed"], 0);
  BOOST_CHECK(isRingAround(lastPost(r, "VIEW_POLYGON", "_inner"), -20, 7, 4));
  r = h->stepAt(-20, 37);  // 30 m north of the point taken: back south at transit speed
  BOOST_CHECK_EQUAL(r.decision["course"], 180);
  BOOST_CHECK_CLOSE(r.decision["speed"], 2.5, 1e-6);
}

BOOST_AUTO_TEST_CASE(no_station_point_warns_and_stays_inactive) {
  Helm h("Behavior = BHV_StationKeep\n{\n name = sk\n}\n", courseSpeedDomain(), "charlie");
  BOOST_REQUIRE(h.problems().empty());
  const auto r = h.stepAt(0, 0);
  BOOST_CHECK(!r.decided);
  BOOST_CHECK(lastPost(r, "BHV_WARNING").find("STATION_POINT_NOT_SET") != std::string::npos);
  BOOST_CHECK(lastPost(r, "VIEW_POLYGON").empty());
}

BOOST_AUTO_TEST_CASE(passive_mode_hibernates_and_reseeks) {
  auto hp = stationAtOrigin(
      " hibernation_radius = 25\n visual_hints = edge_color = khaki\n"
      " visual_hint = vertex_size=3, edge_size=2\n");
  Helm& h = *hp;
  auto r = h.stepAt(0, -30);
  BOOST_CHECK_EQUAL(lastPost(r, "PSKEEP_MODE"), "SEEKING_STATION");
  BOOST_CHECK_CLOSE(r.decision["speed"], 2.5, 1e-6);
  BOOST_CHECK(isRingAround(lastPost(r, "VIEW_POLYGON", "_hibernation"), 0, 0, 25));
  const std::string outer = lastPost(r, "VIEW_POLYGON", "_outer");
  BOOST_CHECK(outer.find("edge_color=khaki") != std::string::npos);
  BOOST_CHECK(outer.find("vertex_size=3") != std::string::npos);
  BOOST_CHECK(outer.find("edge_size=2") != std::string::npos);
  r = h.stepAt(0, -3);  // inside the inner radius
  BOOST_CHECK_EQUAL(lastPost(r, "PSKEEP_MODE"), "HIBERNATING");
  // Drifting out to 20 m (between outer and hibernation radius): still hibernating, speed 0
  // where the normal mode would transit back at 2.5.
  r = h.stepAt(0, -20);
  BOOST_CHECK(lastPost(r, "PSKEEP_MODE").empty());  // unchanged, filtered as a repeat
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_EQUAL(r.decision["speed"], 0);
  r = h.stepAt(0, -26);
  BOOST_CHECK_EQUAL(lastPost(r, "PSKEEP_MODE"), "SEEKING_STATION");
  BOOST_CHECK_CLOSE(r.decision["speed"], 2.5, 1e-6);
  BOOST_CHECK_EQUAL(r.decision["course"], 0);
}

BOOST_AUTO_TEST_CASE(inconsistent_settings_are_reconciled_not_rejected) {
  auto h = stationAtOrigin(
      " inner_radius = 20\n outer_radius = 10\n outer_speed = 3\n transit_speed = 2\n");
  auto r = h->stepAt(0, -21);
  BOOST_CHECK_CLOSE(r.decision["speed"], 3, 1e-6);  // transit raised to outer_speed
  BOOST_CHECK(isRingAround(lastPost(r, "VIEW_POLYGON", "_outer"), 0, 0, 20));
}

BOOST_AUTO_TEST_CASE(bad_values_are_config_errors_naming_the_parameter) {
  const std::pair<const char*, const char*> cases[] = {
      {"station_pt = here",
       "test.bhv: Line 4: station_pt = here (expected x,y or present_position)"},
      {"inner_radius = -3", "test.bhv: Line 4: inner_radius = -3 (expected a non-negative number)"},
      {"center_activate = maybe",
       "test.bhv: Line 4: center_activate = maybe (expected true or false)"},
      {"swing_time = soon", "test.bhv: Line 4: swing_time = soon (expected a number)"},
      {"visual_hints = edge_color",
       "test.bhv: Line 4: visual_hints = edge_color (expected name=value pairs)"},
      {"inner_radiu = 3", "test.bhv: Line 4: inner_radiu = 3"}};
  for (const auto& [line, problem] : cases) {
    Helm h(std::string("Behavior = BHV_StationKeep\n{\n name = sk\n ") + line + "\n}\n");
    const auto& problems = h.problems();
    BOOST_REQUIRE_EQUAL(problems.size(), 1u);
    BOOST_CHECK_EQUAL(problems[0], problem);
  }
}
