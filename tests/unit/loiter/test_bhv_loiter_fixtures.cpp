// BHV_Loiter configured from the fixture missions' own .bhv blocks (../shared): a clone
// without ../shared skips this executable.
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <regex>
#include <string>

#include "AngleUtils.h"
#include "LoiterHelm.h"
#include "PluginHelm.h"
#include "XYFormatUtils.h"

namespace {

// The mission file's BHV_Loiter block, verbatim.
std::string loiterBlock(const std::string& rel) {
  const std::string text = fixtureMissionFile(rel);
  const auto start = text.find("Behavior = BHV_Loiter");
  BOOST_REQUIRE(start != std::string::npos);
  const auto end = text.find('}', start);
  BOOST_REQUIRE(end != std::string::npos);
  return text.substr(start, end - start + 1) + "\n";
}

}  // namespace

// Charlie's block as shipped: counter-clockwise at 1.3 m/s around the radial hexagon.
BOOST_AUTO_TEST_CASE(charlie_block_loiters_counter_clockwise) {
  LoiterHelm h(loiterBlock("s3_charlie/charlie.bhv"));
  BOOST_REQUIRE(h.problems().empty());
  h.step();
  BOOST_CHECK(!h.last.decided);  // MODE is not LOITERING yet
  h.mail("MODE", "LOITERING");
  h.step();
  BOOST_REQUIRE(h.last.decided);
  BOOST_CHECK_CLOSE(h.last.decision["speed"], 1.3, 1e-6);
  BOOST_CHECK_EQUAL(h.post("LOITER_MODE"), "acquiring_external");
  BOOST_CHECK_EQUAL(h.post("LOITER_ACQUIRE"), "1");
  BOOST_CHECK(
      std::regex_match(h.post("LOITER_REPORT"),
                       std::regex("index=[0-5],capture_hits=0,nonmono_hits=0,acquire_mode=true")));
  // The course points at the vertex the behavior names.
  // LOITER_INDEX counts in the traversal order VIEW_POLYGON shows.
  const XYPolygon poly = string_to_poly(h.post("VIEW_POLYGON"));
  const unsigned int i = std::stoul(h.post("LOITER_INDEX"));
  const double to_vertex = relAng(0, 0, poly.get_vx(i), poly.get_vy(i));
  BOOST_CHECK_LE(std::fabs(angle180(h.last.decision["course"] - to_vertex)), 1.0);
  // Rendering: the polygon with Charlie's hints, the next point in yellow.
  const std::string view = h.post("VIEW_POLYGON");
  BOOST_CHECK(view.find("label=LOITER_POLYGON") != std::string::npos);
  BOOST_CHECK(view.find("edge_color=white") != std::string::npos);
  BOOST_CHECK(view.find("vertex_color=invisible") != std::string::npos);
  BOOST_CHECK(h.post("VIEW_POINT").find("vertex_color=yellow") != std::string::npos);

  checkTurns(stableVertexBearings(h, 600), -60);
  BOOST_CHECK_EQUAL(h.latest["LOITER_MODE"], "stable");
  BOOST_CHECK(std::regex_match(
      h.latest["LOITER_REPORT"],
      std::regex("index=[0-5],capture_hits=[0-9]+,nonmono_hits=[0-9]+,acquire_mode=false")));
  BOOST_CHECK_EQUAL(h.latest["LOITER_DIST_TO_POLY"], "0");

  // UP_LOITER = clockwise=true, as Charlie's button does.
  h.mail("UP_LOITER", "clockwise=true");
  checkTurns(stableVertexBearings(h, 600), 60);

  // Leaving the mode erases the next point.
  h.mail("MODE", "RETURNING");
  h.step();
  BOOST_CHECK(h.post("VIEW_POINT").find("active=false") != std::string::npos);
}

// Delta's block as shipped: the old "radial::" polygon and clockwise=best.
BOOST_AUTO_TEST_CASE(delta_block_picks_the_direction_it_is_heading) {
  for (const double start_heading : {90.0, 270.0}) {
    LoiterHelm h(loiterBlock("s4_delta/delta.bhv"));
    BOOST_REQUIRE(h.problems().empty());
    h.mail("MODE", "LOITERING");
    // South of the polygon (centre 20,-80): heading east sweeps counter-clockwise.
    h.x = 20;
    h.y = -160;
    h.heading = start_heading;
    h.step();
    BOOST_REQUIRE(h.last.decided);
    // Named after the vehicle and behavior, not the polygon (the original: henry_loiter).
    BOOST_CHECK(h.post("VIEW_POLYGON").find("label=charlie_loiter") != std::string::npos);
    checkTurns(stableVertexBearings(h, 400), start_heading == 90 ? -45 : 45);
  }
}

// Charlie's pMarineViewer actions on UP_LOITER (charlie.moos), as the helm receives them.
BOOST_AUTO_TEST_CASE(charlie_actions_reshape_and_move_the_polygon) {
  LoiterHelm h(loiterBlock("s3_charlie/charlie.bhv"));
  BOOST_REQUIRE(h.problems().empty());
  h.mail("MODE", "LOITERING");
  h.step();
  auto polygon = [&] { return string_to_poly(h.latest["VIEW_POLYGON"]); };
  BOOST_CHECK_EQUAL(polygon().size(), 6u);

  h.mail("UP_LOITER",
         "polygon = format=ellipse, x=110, y=-75, degs=150, pts=14, major=80, minor=20");
  h.step();
  BOOST_CHECK_EQUAL(polygon().size(), 14u);
  BOOST_CHECK_CLOSE(polygon().get_centroid_x(), 110, 1e-3);
  BOOST_CHECK_EQUAL(h.latest["LOITER_ACQUIRE"], "1");  // a new region is acquired afresh

  h.mail("UP_LOITER", "center_assign = x=100, y=-80");
  h.step();
  BOOST_CHECK_EQUAL(polygon().size(), 14u);  // only the position changes
  BOOST_CHECK_CLOSE(polygon().get_centroid_x(), 100, 1e-3);
  BOOST_CHECK_CLOSE(polygon().get_centroid_y(), -80, 1e-3);

  h.mail("UP_LOITER", "center_assign = 40,-40");
  h.step();
  BOOST_CHECK_CLOSE(polygon().get_centroid_x(), 40, 1e-3);
  BOOST_CHECK_CLOSE(polygon().get_centroid_y(), -40, 1e-3);

  h.mail("UP_LOITER", "polygon = format=radial, x=0, y=-75, radius=40, pts=6");
  h.step();
  BOOST_CHECK_EQUAL(polygon().size(), 6u);

  // center_activate takes effect at the next entry into the loiter mode, not at once.
  h.mail("UP_LOITER", "center_activate = true");
  h.step();
  BOOST_CHECK_CLOSE(polygon().get_centroid_y(), -75, 1e-3);
  h.mail("MODE", "RETURNING");
  h.step();
  h.x = -60;
  h.y = 30;
  h.mail("MODE", "LOITERING");
  h.step();
  BOOST_CHECK_CLOSE(polygon().get_centroid_x(), -60, 1e-3);
  BOOST_CHECK_CLOSE(polygon().get_centroid_y(), 30, 1e-3);
}

// Delta's action UP_LOITER="speed=0": the loiter holds still.
BOOST_AUTO_TEST_CASE(delta_speed_update) {
  LoiterHelm h(loiterBlock("s4_delta/delta.bhv"));
  BOOST_REQUIRE(h.problems().empty());
  h.mail("MODE", "LOITERING");
  h.step();
  BOOST_CHECK_CLOSE(h.last.decision["speed"], 1.3, 1e-6);
  h.mail("UP_LOITER", "speed=0");
  h.step();
  BOOST_REQUIRE(h.last.decided);
  BOOST_CHECK_SMALL(h.last.decision["speed"], 1e-9);
}
