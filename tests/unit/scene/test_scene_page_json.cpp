// What a viewer page is told from the scene alone (ScenePageJson): the settings with an
// app's own added, the active vehicle for the status line and each vehicle's place.
#include <boost/json.hpp>
#include <boost/test/unit_test.hpp>

#include "Scene.h"
#include "ScenePageJson.h"

namespace {

const std::string kAlpha =
    "NAME=alpha,X=10.5,Y=-20.25,SPD=1.5,HDG=90,DEP=2,LAT=43.82529282,LON=-70.33039808,"
    "TYPE=KAYAK,MODE=PARK,TIME=1";

boost::json::object parsed(const std::string& text) { return boost::json::parse(text).as_object(); }

}  // namespace

BOOST_AUTO_TEST_CASE(the_settings_carry_the_apps_own_settings_after_the_scenes) {
  SceneSettings s;
  s.hash_viewable = true;
  const auto j = parsed(pageSettingsJson(s, {{"refresh_mode", "streaming"}}));
  BOOST_TEST(j.at("hash_viewable").as_bool());
  BOOST_TEST(j.at("polygon_viewable_all").is_bool());
  BOOST_TEST(j.at("comms_pulse_viewable_labels").is_bool());
  BOOST_TEST(j.at("datum_color_hex").as_string() == "#ff0000");
  BOOST_TEST(j.at("refresh_mode").as_string() == "streaming");
  BOOST_TEST(!parsed(pageSettingsJson(s)).contains("refresh_mode"));
}

BOOST_AUTO_TEST_CASE(the_active_vehicle_is_null_until_a_report_then_its_state_and_age) {
  Scene scene;
  BOOST_TEST(activeVehicleJson(scene, 0) == "null");
  BOOST_REQUIRE((scene.handleMail("NODE_REPORT_LOCAL", kAlpha, "alpha", 5) == Scene::Mail::Used));
  const auto j = parsed(activeVehicleJson(scene, 7.5));
  BOOST_TEST(j.at("name").as_string() == "alpha");
  BOOST_TEST(j.at("x").to_number<double>() == 10.5);
  BOOST_TEST(j.at("y").to_number<double>() == -20.25);
  BOOST_TEST(j.at("spd").to_number<double>() == 1.5);
  BOOST_TEST(j.at("hdg").to_number<double>() == 90);
  BOOST_TEST(j.at("dep").to_number<double>() == 2);
  BOOST_TEST(j.at("age").to_number<double>() == 2.5);
  // Degrees keep eight decimals (a centimetre is about 1e-7 degrees).
  BOOST_TEST(j.at("lat").to_number<double>() == 43.82529282, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(the_positions_name_every_vehicle) {
  Scene scene;
  BOOST_TEST(vehiclePositionsJson(scene) == "{}");
  scene.handleMail("NODE_REPORT_LOCAL", kAlpha, "alpha", 5);
  scene.handleMail("NODE_REPORT_LOCAL", "NAME=ben,X=-3,Y=4,SPD=0,HDG=0,TYPE=kayak,TIME=1", "ben",
                   5);
  const auto j = parsed(vehiclePositionsJson(scene));
  BOOST_TEST(j.size() == 2u);
  BOOST_TEST(j.at("ben").at("x").to_number<double>() == -3);
  BOOST_TEST(j.at("alpha").at("y").to_number<double>() == -20.25);
}
