#include <boost/test/unit_test.hpp>
#include <cmath>
#include <string>

#include "BehaviorTestHelm.h"
#include "ConvexBuffer.h"
#include "RecoveryHeadings.h"
#include "XYFormatUtils.h"

namespace {
// Guide 25.3.1: a core polygon and the save (5 m) and halt (10 m) polygons drawn around it.
const char* const kCore = "pts={-70.38,-49.97:56.12,10:90.39,-62.28:-36.11,-122.25}";
const char* const kGuideSave =
    "pts={-74.9,-52.1:-75.4,-49.6:-74.5,-47.1:-72.5,-45.5:54,14.5:56.5,15:60.6,12.1:94.9,-60.1:"
    "95.4,-62.7:94.5,-65.1:92.5,-66.8:-34,-126.8:-36.5,-127.2:-40.6,-124.4}";
const char* const kGuideHalt =
    "pts={-79.4,-54.3:-80.3,-49.2:-78.6,-44.3:-74.7,-40.9:51.8,19:56.9,20:65.2,14.3:99.4,-58:"
    "100.4,-63.1:98.6,-68:94.7,-71.3:-31.8,-131.3:-36.9,-132.2:-45.1,-126.5}";
}  // namespace

// save_dist = 5 and halt_dist = 10 give the guide's polygons: each of its vertices lies
// on our grown polygon's boundary, to the guide's one decimal and our corner chords.
BOOST_AUTO_TEST_CASE(convex_buffer_matches_the_guides_polygons) {
  const XYPolygon core = string_to_poly(kCore);
  BOOST_REQUIRE(core.is_convex());
  for (const auto& [dist, spec] :
       {std::pair<double, const char*>{5, kGuideSave}, {10, kGuideHalt}}) {
    const XYPolygon ours = bufferConvexPolygon(core, dist);
    BOOST_CHECK(ours.is_convex());
    const XYPolygon guide = string_to_poly(spec);
    BOOST_REQUIRE(guide.size() == 14);
    for (unsigned int i = 0; i < guide.size(); ++i) {
      const double gx = guide.get_vx(i), gy = guide.get_vy(i);
      BOOST_CHECK_CLOSE(core.dist_to_poly(gx, gy), dist, 6.0);         // the guide's rounding
      BOOST_CHECK_LT(ours.dist_to_poly(gx, gy), 0.35 + dist * 0.035);  // outside by a chord
    }
  }
  // Unchanged for 0; a square grown by 2 reaches 2 m beyond its edges and rounds corners.
  BOOST_CHECK_EQUAL(bufferConvexPolygon(core, 0).get_spec(), core.get_spec());
  const XYPolygon sq = bufferConvexPolygon(string_to_poly("pts={0,0:10,0:10,10:0,10}"), 2);
  BOOST_CHECK(sq.contains(11.9, 5) && !sq.contains(12.1, 5));
  BOOST_CHECK(sq.contains(11.3, 11.3) && !sq.contains(11.6, 11.6));
}

// Guide eq. 6: the shortest ray into the polygon scores 100, the longest 0, misses 0.
BOOST_AUTO_TEST_CASE(recovery_heading_utilities) {
  const XYPolygon box = string_to_poly("pts={10,-5:20,-5:20,5:10,5}");
  const auto u = recoveryHeadingUtilities(box, 0, 0, {90, 64, 63, 0, 270});
  BOOST_CHECK_CLOSE(u[0], 100, 1e-9);  // 10 m due east
  BOOST_CHECK_LT(u[1], 5);             // nearly the corner ray, 11.1 m
  BOOST_CHECK_EQUAL(u[2], 0);          // the longest ray hitting, or none
  BOOST_CHECK_EQUAL(u[3], 0);
  BOOST_CHECK_EQUAL(u[4], 0);
  // r_min 10, r_max 50, r 30 -> 50 (inventory fact 82), along one line of three rays.
  const XYPolygon far = string_to_poly("pts={-100,10:100,10:100,60:-100,60}");
  const auto v = recoveryHeadingUtilities(
      far, 0, 0, {0, std::acos(10.0 / 30) * 180 / M_PI, std::acos(10.0 / 50) * 180 / M_PI});
  BOOST_CHECK_CLOSE(v[0], 100, 1e-9);
  BOOST_CHECK_CLOSE(v[1], 50, 1e-6);
  BOOST_CHECK_SMALL(v[2], 1e-6);
}

namespace {
// Listing 25.8 with flags, and a cruise behavior that would take the vehicle away.
std::string opregion(const std::string& extra) {
  return "Behavior = BHV_OpRegionV24\n{\n name = opr24\n pwt = 300\n updates = OPR_UPDATES\n"
         " core_poly = pts={-80,-50:-30,-175:150,-100:95,25}\n save_dist = 5\n halt_dist = 15\n"
         " save_flag = SAVE = out\n savex_flag = RECOVER_POSITION=$[OSX],$[OSY]\n"
         " breached_poly_flag = HALTED = poly\n breached_time_flag = HALTED = time\n"
         " breached_depth_flag = HALTED = depth\n" +
         extra +
         "}\n"
         "Behavior = BHV_ConstantHeading\n{\n name = ch\n heading = 45\n pwt = 50\n"
         " duration = no-time-limit\n}\n"
         "Behavior = BHV_ConstantSpeed\n{\n name = cs\n speed = 2\n pwt = 10\n"
         " duration = no-time-limit\n}\n";
}

bool rayMeets(const std::string& poly_spec, double x, double y, double heading) {
  return string_to_poly(poly_spec).dist_to_poly(x, y, heading) >= 0;
}
}  // namespace

// Inside: no function. Out of the save polygon (after being in it): save_flag once,
// savex_flag each time, and a function turning the vehicle back toward the polygon.
// Beyond the halt polygon for trigger_exit_time: breached_poly_flag once and all-stop,
// until `reset = true` comes on the updates variable.
BOOST_AUTO_TEST_CASE(opregion_recovers_and_halts) {
  CleanHelm h(opregion(" runx_flag = SAVE_POLY_SPEC = $[SAVE_POLY]\n"));
  h.mail("NAV_HEADING", 45.0);
  auto r = h.stepAt(30, -60);
  BOOST_CHECK_CLOSE(r.decision.at("course"), 45, 1e-9);
  BOOST_CHECK_EQUAL(postsOf(r, "VIEW_POLYGON").size(), 3u);  // core, save, halt
  const std::string save = lastPost(r, "SAVE_POLY_SPEC");
  BOOST_REQUIRE(!save.empty());
  h.stepAt(30, -60, 0.5);
  h.stepAt(30, -60, 0.5);  // 1 s inside the halt polygon: it counts from now on

  const double ox = 95 + 8 / std::sqrt(2.0), oy = 25 + 8 / std::sqrt(2.0);  // 8 m out
  r = h.stepAt(ox, oy);
  BOOST_CHECK_EQUAL(lastPost(r, "SAVE"), "out");
  BOOST_CHECK_EQUAL(lastPost(r, "RECOVER_POSITION"), "100.66,30.66");
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_MESSAGE(rayMeets(save, ox, oy, r.decision.at("course")),
                      "course " << r.decision.at("course") << " leads away from the save area");
  r = h.stepAt(ox - 0.5, oy - 0.5);
  BOOST_CHECK_EQUAL(lastPost(r, "SAVE"), "");  // once
  BOOST_CHECK_EQUAL(lastPost(r, "RECOVER_POSITION"), "100.16,30.16");

  const double hx = 95 + 20 / std::sqrt(2.0), hy = 25 + 20 / std::sqrt(2.0);  // 20 m out
  r = h.stepAt(hx, hy, 0.25);                                                 // out from here
  BOOST_CHECK(r.decided);
  r = h.stepAt(hx, hy, 0.25);
  BOOST_CHECK(r.decided);  // 0.25 s out: not yet trigger_exit_time
  r = h.stepAt(hx, hy, 0.25);
  BOOST_CHECK_EQUAL(lastPost(r, "HALTED"), "poly");
  BOOST_CHECK(!r.decided);
  BOOST_CHECK_EQUAL(lastPost(r, "IVPHELM_ALLSTOP"), "BehaviorError");
  r = h.stepAt(30, -60);
  BOOST_CHECK(!r.decided);  // held, even back inside
  h.mail("OPR_UPDATES", "reset=true");
  r = h.stepAt(30, -60);
  BOOST_CHECK(r.decided);
  BOOST_CHECK_EQUAL(lastPost(r, "IVPHELM_ALLSTOP"), "clear");
}

// trigger_on_poly_entry (default): launched outside the halt polygon, no breach until the
// vehicle has been inside it; with false, at once.
BOOST_AUTO_TEST_CASE(opregion_halt_trigger_on_entry) {
  CleanHelm h(opregion(""));
  for (int i = 0; i < 3; ++i) BOOST_CHECK(h.stepAt(300, 300).decided);
  CleanHelm g(opregion(" trigger_on_poly_entry = false\n"));
  g.stepAt(300, 300);
  BOOST_CHECK_EQUAL(lastPost(g.stepAt(300, 300), "HALTED"), "poly");
}

// max_time counts from helm start, max_depth checks NAV_DEPTH; the *_LEFT macros are
// whole numbers until within 10 of the limit.
BOOST_AUTO_TEST_CASE(opregion_time_and_depth) {
  CleanHelm t(opregion(" max_time = 12\n runx_flag = LEFT = $[TIME_LEFT]\n"));
  auto r = t.stepAt(30, -60);
  BOOST_CHECK_EQUAL(lastPost(r, "LEFT"), "12");
  r = t.stepAt(30, -60, 2.5);
  BOOST_CHECK_EQUAL(lastPost(r, "LEFT"), "9.5");
  r = t.stepAt(30, -60, 10);
  BOOST_CHECK_EQUAL(lastPost(r, "HALTED"), "time");
  BOOST_CHECK(!r.decided);

  CleanHelm d(opregion(" max_depth = 10\n"));
  d.mail("NAV_DEPTH", 9.0);
  BOOST_CHECK(d.stepAt(30, -60).decided);
  d.mail("NAV_DEPTH", 10.5);
  r = d.stepAt(30, -60);
  BOOST_CHECK_EQUAL(lastPost(r, "HALTED"), "depth");
  BOOST_CHECK_NE(lastPost(r, "BHV_ERROR").find("max depth"), std::string::npos);
}

// Guide 25.4: speed counts 50/50 with heading while the vehicle heads away from the save
// polygon, 5/95 once it heads for it; the speed peak is the save speed (0.8 m/s default).
BOOST_AUTO_TEST_CASE(opregion_function_weights) {
  const Params params{{"core_poly", "pts={0,0:100,0:100,100:0,100}"}, {"save_dist", "0"}};
  for (const double heading : {45.0, 225.0}) {  // from (110,110): away, then toward it
    LoneBehavior o("BHV_OpRegionV24", courseSpeedDomain(), params);
    o.created.behavior->onSetParamComplete();
    o.buffer.setValue("NAV_X", 50.0);
    o.buffer.setValue("NAV_Y", 50.0);
    BOOST_CHECK(!o.run(1));  // inside: nothing, but now it has been inside
    o.buffer.setValue("NAV_X", 110.0);
    o.buffer.setValue("NAV_Y", 110.0);
    o.buffer.setValue("NAV_HEADING", heading);
    const auto f = o.run(2);
    BOOST_REQUIRE(f);
    BOOST_REQUIRE_EQUAL(f->getDim(), 2);
    double peak = 0, fast = 0;
    BOOST_REQUIRE(f->evalPoint({225, 0.8}, peak));
    BOOST_REQUIRE(f->evalPoint({225, 3.0}, fast));
    BOOST_CHECK_CLOSE(peak - fast, heading == 45 ? 50 : 5, 1.0);
  }
}

BOOST_AUTO_TEST_CASE(opregion_configuration) {
  // A save buffer wider than the halt buffer is narrowed to it.
  CleanHelm h(
      "Behavior = BHV_OpRegionV24\n{\n name = o\n core_poly = pts={0,0:10,0:10,10:0,10}\n"
      " save_dist = 20\n halt_dist = 10\n runx_flag = S = $[SAVE_POLY]\n"
      " runx_flag = H = $[HALT_POLY]\n}\n");
  const auto r = h.stepAt(5, 5);
  BOOST_CHECK(!lastPost(r, "S").empty());
  BOOST_CHECK_EQUAL(lastPost(r, "S"), lastPost(r, "H"));
  PluginHelm bad("Behavior = BHV_OpRegionV24\n{\n core_poly = pts={0,0:10,10:10,0:0,10}\n}\n");
  BOOST_REQUIRE_EQUAL(bad.problems().size(), 1u);
  BOOST_CHECK_NE(bad.problems()[0].find("expected a convex polygon"), std::string::npos);
}
