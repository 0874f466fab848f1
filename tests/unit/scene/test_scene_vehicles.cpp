// Vehicles from node reports: position, trails, TRAIL_RESET, the stale label and removal
// rules of users guide 46.9.2, the name filter and the active vehicle.
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "Scene.h"
#include "SceneDrawing.h"

namespace {

const std::string kAlpha =
    "NAME=alpha,X=0.14,Y=-0.8,SPD=1.12,HDG=163.11,DEP=0,LAT=43.82529282,LON=-70.33039808,"
    "TYPE=KAYAK,MODE=MODE@ACTIVE:SURVEYING,ALLSTOP=clear,INDEX=87,YAW=-1.2759847,"
    "TIME=17979063123.37,LENGTH=4";

std::string report(const std::string& name, double x, double y) {
  return "NAME=" + name + ",X=" + std::to_string(x) + ",Y=" + std::to_string(y) +
         ",SPD=1,HDG=90,TYPE=kayak,MODE=PARK,TIME=1";
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_local_report_places_the_vehicle_at_its_x_y) {
  Scene scene;
  BOOST_TEST((scene.handleMail("NODE_REPORT_LOCAL", kAlpha, "alpha", 5) == Scene::Mail::Used));
  const Scene::Vehicle* v = scene.vehicle("alpha");
  BOOST_REQUIRE(v);
  BOOST_TEST(v->x == 0.14);
  BOOST_TEST(v->y == -0.8);
  BOOST_TEST(v->record.heading.value() == 163.11);
  BOOST_TEST(scene.activeVehicle() == "alpha");
  BOOST_TEST(vehicleLabel(scene, *v, 5) == "alpha (SURVEYING)");
}

BOOST_AUTO_TEST_CASE(a_lat_lon_report_is_placed_through_the_datum) {
  Scene scene;
  // Without a datum a LAT/LON-only report cannot be placed.
  const std::string ben =
      "NAME=ben,SPD=0,HDG=180,DEP=0,LAT=43.82532604,LON=-70.32816205,"
      "TYPE=kayak,COLOR=red,MODE=PARK,ALLSTOP=ManualOverride,INDEX=23";
  BOOST_TEST((scene.handleMail("NODE_REPORT", ben, "ben", 1) == Scene::Mail::Bad));
  BOOST_REQUIRE(scene.setDatum(43.825300, -70.330400));  // Forest Lake, the fixtures' datum
  BOOST_TEST((scene.handleMail("NODE_REPORT", ben, "ben", 1) == Scene::Mail::Used));
  const Scene::Vehicle* v = scene.vehicle("ben");
  BOOST_REQUIRE(v);
  BOOST_TEST(v->x == 180.0, boost::test_tools::tolerance(0.5));
  BOOST_TEST(std::abs(v->y) < 0.5);  // ben starts at (180,0) in the fixture m2_berta
  BOOST_TEST(vehicleLabel(scene, *v, 1) == "ben (PARK) (ManualOverride)");
  BOOST_TEST((scene.handleMail("NODE_REPORT", "garbage", "", 1) == Scene::Mail::Bad));
}

BOOST_AUTO_TEST_CASE(trails_keep_the_last_trails_length_positions_and_reset) {
  Scene scene;
  std::string why;
  BOOST_REQUIRE(scene.settings().set("trails_length", "3", why));
  for (int i = 0; i < 5; ++i) scene.handleMail("NODE_REPORT", report("abe", i, 0), "abe", i);
  scene.handleMail("NODE_REPORT", report("ben", 9, 9), "ben", 5);
  const Scene::Vehicle* abe = scene.vehicle("abe");
  BOOST_TEST(abe->trail.size() == 3u);
  BOOST_TEST(abe->trail.front().first == 2);
  BOOST_TEST(abe->trail.back().first == 4);
  scene.handleMail("TRAIL_RESET", "abe", "", 6);
  BOOST_TEST(scene.vehicle("abe")->trail.empty());
  BOOST_TEST(scene.vehicle("ben")->trail.size() == 1u);
  scene.handleMail("TRAIL_RESET", "all", "", 6);
  BOOST_TEST(scene.vehicle("ben")->trail.empty());
}

BOOST_AUTO_TEST_CASE(a_silent_vehicle_is_labelled_stale_then_removed_in_simulation) {
  Scene scene;
  scene.setTimeWarp(10);
  std::string why;
  scene.settings().set("stale_report_thresh", "10", why);
  scene.settings().set("stale_remove_thresh", "18", why);  // m2_berta's settings
  scene.handleMail("NODE_REPORT", report("gilda", 1, 1), "gilda", 100);
  const Scene::Vehicle& v = *scene.vehicle("gilda");
  BOOST_TEST(!scene.isStale(v, 109));
  BOOST_TEST(scene.isStale(v, 111));
  BOOST_TEST(vehicleLabel(scene, v, 131) == "gilda (PARK) (Stale Report: 31)");
  scene.update(127);
  BOOST_TEST(scene.vehicle("gilda"));
  scene.update(128.5);
  BOOST_TEST(!scene.vehicle("gilda"));
  BOOST_TEST(scene.activeVehicle().empty());
}

BOOST_AUTO_TEST_CASE(in_the_field_stale_vehicles_stay_until_removed) {
  Scene scene;  // warp 1: field vehicles
  scene.handleMail("NODE_REPORT", report("henry", 1, 1), "henry", 0);
  scene.handleMail("NODE_REPORT", report("gus", 1, 1), "gus", 200);
  scene.update(1000);
  BOOST_TEST(scene.vehicles().size() == 2u);
  BOOST_TEST(scene.removeStale(210) == 1u);
  BOOST_TEST(!scene.vehicle("henry"));
  BOOST_TEST(scene.vehicle("gus"));
}

BOOST_AUTO_TEST_CASE(ignore_and_match_names_filter_vehicles_and_shapes) {
  Scene scene;
  scene.addMatchNames("ben, deb");
  scene.addIgnoreNames("deb");
  BOOST_TEST(
      (scene.handleMail("NODE_REPORT", report("abe", 0, 0), "abe", 0) == Scene::Mail::Filtered));
  BOOST_TEST((scene.handleMail("NODE_REPORT", report("ben", 0, 0), "ben", 0) == Scene::Mail::Used));
  BOOST_TEST(
      (scene.handleMail("NODE_REPORT", report("deb", 0, 0), "deb", 0) == Scene::Mail::Filtered));
  BOOST_TEST(
      (scene.handleMail("VIEW_POINT", "x=1,y=1,label=p", "abe", 0) == Scene::Mail::Filtered));
  BOOST_TEST((scene.handleMail("VIEW_POINT", "x=1,y=1,label=p", "ben", 0) == Scene::Mail::Used));
  BOOST_TEST((scene.handleMail("DEPLOY", "true", "ben", 0) == Scene::Mail::NotMine));
}

BOOST_AUTO_TEST_CASE(the_active_vehicle_cycles_and_is_drawn_in_the_active_color) {
  Scene scene;
  scene.handleMail("NODE_REPORT", report("abe", 0, 0), "abe", 0);
  scene.handleMail("NODE_REPORT", report("ben", 50, 0), "ben", 0);
  scene.handleMail("NODE_REPORT", report("cal", 100, 0), "cal", 0);
  BOOST_TEST(scene.activeVehicle() == "abe");
  scene.cycleActiveVehicle();
  BOOST_TEST(scene.activeVehicle() == "ben");
  scene.cycleActiveVehicle();
  scene.cycleActiveVehicle();
  BOOST_TEST(scene.activeVehicle() == "abe");
  auto abe = drawVehicle(scene, *scene.vehicle("abe"), 0);
  auto ben = drawVehicle(scene, *scene.vehicle("ben"), 0);
  BOOST_TEST(abe->prims[0].fill.hex() == "#ff0000");
  BOOST_TEST(ben->prims[0].fill.hex() == "#ffff00");
  BOOST_TEST(scene.closestVehicle(90, 5) == "cal");
}
