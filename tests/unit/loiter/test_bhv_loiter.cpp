#include <boost/test/unit_test.hpp>
#include <cmath>
#include <regex>
#include <string>

#include "AngleUtils.h"
#include "LoiterHelm.h"
#include "PluginHelm.h"
#include "XYFormatUtils.h"

BOOST_AUTO_TEST_CASE(post_suffix_center_updates_and_alt_speed) {
  LoiterHelm h(
      "Behavior = BHV_Loiter\n{\n name = loiter\n updates = NEW_CONFIG\n speed = 2\n"
      " speed_alt = 1\n post_suffix = HENRY\n"
      " polygon = format=radial, x=0, y=-75, radius=40, pts=6, snap=1, label=Lima\n}\n");
  BOOST_REQUIRE(h.problems().empty());
  h.step();
  BOOST_CHECK(!h.post("LOITER_INDEX_HENRY").empty());
  BOOST_CHECK(!h.post("LOITER_REPORT_HENRY").empty());
  BOOST_CHECK(!h.post("LOITER_ACQUIRE_HENRY").empty());
  BOOST_CHECK(!h.post("LOITER_DIST_TO_POLY_HENRY").empty());
  BOOST_CHECK(h.post("LOITER_INDEX").empty());
  BOOST_CHECK_CLOSE(h.last.decision["speed"], 2, 1e-6);
  // Named after the vehicle and behavior, not the polygon's own label, as the original.
  BOOST_CHECK(h.post("VIEW_POLYGON").find("label=charlie_loiter") != std::string::npos);
  // Guide defaults of the hints.
  BOOST_CHECK(h.post("VIEW_POLYGON").find("vertex_color=dodger_blue") != std::string::npos);

  h.mail("NEW_CONFIG", "use_alt_speed=true");
  h.step();
  BOOST_CHECK_CLOSE(h.last.decision["speed"], 1, 1e-6);
  h.mail("NEW_CONFIG", "use_alt_speed=false");
  h.step();
  BOOST_CHECK_CLOSE(h.last.decision["speed"], 2, 1e-6);

  // §26.3.2: center_assign and ycenter_assign move the polygon 75 m north.
  h.mail("NEW_CONFIG", "center_assign = 0,0");
  h.step();
  XYPolygon moved = string_to_poly(h.post("VIEW_POLYGON"));
  BOOST_CHECK_SMALL(moved.get_centroid_y(), 1e-3);
  h.mail("NEW_CONFIG", "ycenter_assign = -75");
  h.step();
  moved = string_to_poly(h.post("VIEW_POLYGON"));
  BOOST_CHECK_CLOSE(moved.get_centroid_y(), -75, 1e-3);
  h.mail("NEW_CONFIG", "xcenter_assign = 30");
  h.step();
  moved = string_to_poly(h.post("VIEW_POLYGON"));
  BOOST_CHECK_CLOSE(moved.get_centroid_x(), 30, 1e-3);
  BOOST_CHECK_CLOSE(moved.get_centroid_y(), -75, 1e-3);
  BOOST_CHECK_EQUAL(h.latest["LOITER_ACQUIRE_HENRY"], "1");
}

BOOST_AUTO_TEST_CASE(center_activate_centres_on_the_vehicle) {
  LoiterHelm h(
      "Behavior = BHV_Loiter\n{\n name = loiter\n condition = LOITER = true\n"
      " center_activate = true\n speed = 1\n"
      " polygon = format=radial, x=0, y=0, radius=20, pts=8\n}\n");
  BOOST_REQUIRE(h.problems().empty());
  h.x = 100;
  h.y = -50;
  h.mail("LOITER", "true");
  h.step();
  const XYPolygon poly = string_to_poly(h.post("VIEW_POLYGON"));
  BOOST_CHECK_CLOSE(poly.get_centroid_x(), 100, 1e-3);
  BOOST_CHECK_CLOSE(poly.get_centroid_y(), -50, 1e-3);
  BOOST_CHECK_EQUAL(h.post("LOITER_MODE"), "acquiring_internal");
}

BOOST_AUTO_TEST_CASE(bad_configuration_names_the_line) {
  const std::pair<const char*, const char*> bad[] = {
      {"polygon = 0,0:10,10:0,10:10,0",
       "test.bhv: Line 3: polygon = 0,0:10,10:0,10:10,0"},  // crossed
      {"clockwise = sometimes", "test.bhv: Line 3: clockwise = sometimes"},
      {"acquire_dist = -1", "test.bhv: Line 3: acquire_dist = -1"},
      {"center_assign = here", "test.bhv: Line 3: center_assign = here"},
  };
  for (const auto& [line, problem] : bad) {
    LoiterHelm h(std::string("Behavior = BHV_Loiter\n{\n ") + line + "\n}\n");
    BOOST_REQUIRE_EQUAL(h.problems().size(), 1u);
    BOOST_CHECK_EQUAL(h.problems()[0], problem);
  }
}

// Listing 26.12 as printed (spaces around the hint '=', the old "radial::" polygon, the
// -2 spiral factor): every line is accepted and the block drives.
BOOST_AUTO_TEST_CASE(guide_listing_26_12_is_accepted) {
  LoiterHelm h(R"(
Behavior = BHV_Loiter
{
    // General Behavior Parameters
    // -----
    name      = transit           // example
    pwt       = 100               // default
    condition = MODE==LOITERING // example
    updates   = LOITER_UPDATES   // example

    // Parameters specific to this behavior
    // -----
        acquire_dist = 10          // default
        capture_radius = 3         // default
        center_activate = false    // default
            clockwise = true       // default
        slip_radius = 15           // default
            speed = 0              // default
        spiral_factor = -2         // default

        polygon = radial:: x=5,y=8,radius=20,pts=8 // example
        post_suffix = HENRY           // example

        center_assign = 40,50        // example
        xcenter_assign = 40          // example
        ycenter_assign = 50          // example

        visual_hints = vertex_size = 1 // default
        visual_hints = edge_size     = 1 // default
        visual_hints = vertex_color = dodger_blue // default
        visual_hints = edge_color   = white    // default
        visual_hints = nextpt_color = yellow   // default
        visual_hints = nextpt_lcolor = aqua     // default
        visual_hints = nextpt_vertex_size = 5 // default
        visual_hints = label        = zone3    // example
}
)");
  for (const auto& p : h.problems()) BOOST_ERROR(p);
  h.mail("MODE", "LOITERING");
  h.step();
  BOOST_CHECK_EQUAL(h.post("LOITER_MODE_HENRY"), "acquiring_external");
  const XYPolygon poly = string_to_poly(h.post("VIEW_POLYGON"));
  BOOST_CHECK_EQUAL(poly.size(), 8u);
  BOOST_CHECK_CLOSE(poly.get_centroid_x(), 40, 1e-3);  // center_assign = 40,50
  BOOST_CHECK_CLOSE(poly.get_centroid_y(), 50, 1e-3);
  BOOST_CHECK_EQUAL(poly.get_label(), "zone3");
}
