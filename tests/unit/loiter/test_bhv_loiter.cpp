#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "AngleUtils.h"
#include "PluginHelm.h"
#include "XYFormatUtils.h"

namespace {

// A vehicle under a helm holding this build's plugins: it turns and speeds up instantly to
// what the helm decides.
struct LoiterHelm {
  PluginHelm helm;
  double x = 0, y = 0, heading = 0;
  HelmIterationResult last;
  std::map<std::string, std::string> latest;  // the helm posts only changes

  explicit LoiterHelm(const std::string& bhv) : helm(bhv, courseSpeedDomain(), "charlie") {}
  const std::vector<std::string>& problems() const { return helm.problems(); }
  void mail(const std::string& var, const std::string& v) { helm.mail(var, v); }
  // One helm iteration at the present pose, then one second of travel.
  HelmIterationResult& step() {
    helm.mail("NAV_HEADING", heading);
    last = helm.stepAt(x, y);
    for (const auto& p : last.posts) latest[p.var] = p.valueText();
    if (last.decided) {
      heading = last.decision["course"];
      const double speed = last.decision["speed"];
      helm.mail("NAV_SPEED", speed);
      x += speed * std::sin(degToRadians(heading));
      y += speed * std::cos(degToRadians(heading));
    }
    return last;
  }
  std::string post(const std::string& var) const { return lastPost(last, var); }
};

std::string fixtureText(const std::string& rel) {
  const char* shared = std::getenv("MOOSIVP_SHARED");
  std::ifstream in(std::string(shared ? shared : "../shared") + "/fixtures/missions/" + rel);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The mission file's BHV_Loiter block, verbatim.
std::string loiterBlock(const std::string& rel) {
  const std::string text = fixtureText(rel);
  const auto start = text.find("Behavior = BHV_Loiter");
  BOOST_REQUIRE(start != std::string::npos);
  const auto end = text.find('}', start);
  BOOST_REQUIRE(end != std::string::npos);
  return text.substr(start, end - start + 1) + "\n";
}

// Bearing from the polygon centre to the vertex the behavior reports heading for.
double vertexBearing(const XYPolygon& poly, const std::string& index) {
  const unsigned int i = std::stoul(index);
  return relAng(poly.get_centroid_x(), poly.get_centroid_y(), poly.get_vx(i), poly.get_vy(i));
}

// Flies `iterations` steps and returns the successive vertex bearings LOITER_INDEX names
// once stable.
std::vector<double> stableVertexBearings(LoiterHelm& h, const XYPolygon& poly, int iterations) {
  std::vector<double> out;
  std::string prev;
  for (int i = 0; i < iterations; ++i) {
    h.step();
    const std::string index = h.latest["LOITER_INDEX"];
    if (index != prev && h.latest["LOITER_ACQUIRE"] == "0")
      out.push_back(vertexBearing(poly, index));
    prev = index;
  }
  return out;
}

void checkTurns(const std::vector<double>& bearings, double step) {
  BOOST_REQUIRE_GE(bearings.size(), 4u);
  for (size_t i = 1; i < bearings.size(); ++i)
    BOOST_CHECK_CLOSE(angle180(bearings[i] - bearings[i - 1]), step, 1);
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
  const XYPolygon poly = string_to_poly("format=radial, x=0, y=-75, radius=40, pts=6, snap=1");
  const unsigned int i = std::stoul(h.post("LOITER_INDEX"));
  const double to_vertex = relAng(0, 0, poly.get_vx(i), poly.get_vy(i));
  BOOST_CHECK_LE(std::fabs(angle180(h.last.decision["course"] - to_vertex)), 1.0);
  // Rendering: the polygon with Charlie's hints, the next point in yellow.
  const std::string view = h.post("VIEW_POLYGON");
  BOOST_CHECK(view.find("label=LOITER_POLYGON") != std::string::npos);
  BOOST_CHECK(view.find("edge_color=white") != std::string::npos);
  BOOST_CHECK(view.find("vertex_color=invisible") != std::string::npos);
  BOOST_CHECK(h.post("VIEW_POINT").find("vertex_color=yellow") != std::string::npos);

  checkTurns(stableVertexBearings(h, poly, 600), -60);
  BOOST_CHECK_EQUAL(h.latest["LOITER_MODE"], "stable");
  BOOST_CHECK(std::regex_match(
      h.latest["LOITER_REPORT"],
      std::regex("index=[0-5],capture_hits=[0-9]+,nonmono_hits=[0-9]+,acquire_mode=false")));
  BOOST_CHECK_EQUAL(h.latest["LOITER_DIST_TO_POLY"], "0");

  // UP_LOITER = clockwise=true, as Charlie's button does.
  h.mail("UP_LOITER", "clockwise=true");
  checkTurns(stableVertexBearings(h, poly, 600), 60);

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
    BOOST_CHECK(h.post("VIEW_POLYGON").find("label=DUDLEY_LOITER") != std::string::npos);
    const XYPolygon poly = string_to_poly("format=radial, x=20, y=-80, radius=20, pts=8, snap=1");
    checkTurns(stableVertexBearings(h, poly, 400), start_heading == 90 ? -45 : 45);
  }
}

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
  BOOST_CHECK(h.post("VIEW_POLYGON").find("label=Lima") != std::string::npos);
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
      {"polygon = 0,0:10,10:0,10:10,0", "test.bhv:3: polygon = 0,0:10,10:0,10:10,0"},  // crossed
      {"clockwise = sometimes", "test.bhv:3: clockwise = sometimes"},
      {"acquire_dist = -1", "test.bhv:3: acquire_dist = -1"},
      {"center_assign = here", "test.bhv:3: center_assign = here"},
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
