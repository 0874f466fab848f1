#include <boost/test/unit_test.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "AppUnitTest.h"
#include "InProcessComms.h"
#include "USimCurrent.h"

using moos::test::appcastText;

namespace {

// A field file in a fresh temporary folder, removed with the object.
struct FieldFile {
  explicit FieldFile(const std::string& text) {
    dir = std::filesystem::temp_directory_path() /
          ("usc_test_" + std::to_string(::getpid()) + "_" + std::to_string(++count));
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "field.cfd") << text;
  }
  ~FieldFile() { std::filesystem::remove_all(dir); }
  std::string path() const { return (dir / "field.cfd").string(); }
  std::filesystem::path dir;
  static inline int count = 0;
};

std::string missionWith(const std::string& block_lines) {
  return "TERM_REPORTING = false\nProcessConfig = uSimCurrent\n{\n" + block_lines + "}\n";
}

// The app started on a field file with the given text, connected.
struct StartedOnField {
  explicit StartedOnField(const std::string& field_text) : file(field_text) {
    const std::string mission = missionWith("  current_field = " + file.path() + "\n");
    BOOST_REQUIRE(app.StartUp("uSimCurrent", MissionFile::fromString(mission, "a.moos"), comms));
    comms.Connect();
  }
  FieldFile file;
  USimCurrent app;
  InProcessComms comms{"uSimCurrent"};
};
}  // namespace

BOOST_AUTO_TEST_CASE(posts_the_drift_at_the_vehicle_position) {
  StartedOnField run("0,0,90,1\n100,0,0,1\n");
  USimCurrent& app = run.app;
  InProcessComms& comms = run.comms;
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u);
  BOOST_TEST(app.fieldLoaded());
  app.Step();
  BOOST_TEST(comms.Subscriptions().has("NAV_X"));
  BOOST_TEST(comms.Subscriptions().has("NAV_Y"));
  BOOST_REQUIRE(comms.PostedTo("USC_CFIELD_SUMMARY").size() == 1u);
  BOOST_TEST(comms.PostedTo("USC_CFIELD_SUMMARY")[0].GetString() == "samples=2,radius=unlimited");
  BOOST_REQUIRE(comms.PostedTo("VIEW_VECTOR").size() == 2u);
  BOOST_TEST(comms.PostedTo("VIEW_VECTOR")[1].GetString() == "x=100,y=0,ang=0,mag=1,label=usc_1");
  BOOST_TEST(comms.PostedTo("DRIFT_VECTOR").empty());  // position not known yet

  comms.Deliver("NAV_X", 0.0);
  comms.Deliver("NAV_Y", 0.0);
  app.Step();
  BOOST_REQUIRE(comms.PostedTo("DRIFT_VECTOR").size() == 1u);
  BOOST_TEST(comms.PostedTo("DRIFT_VECTOR")[0].GetString() == "90, 1");
  comms.Deliver("NAV_X", 50.0);
  app.Step();
  BOOST_TEST(comms.PostedTo("DRIFT_VECTOR").back().GetString() == "45, 0.7071");
  BOOST_TEST(appcastText(app).find("DRIFT_VECTOR:       45, 0.7071") != std::string::npos,
             appcastText(app));
}

BOOST_AUTO_TEST_CASE(file_is_found_next_to_the_mission_and_can_be_inactive) {
  FieldFile file("radius = 5\n0,0,180,0.2\n");
  const std::string mission =
      missionWith("  current_field = field.cfd\n  current_field_active = false\n");
  USimCurrent app;
  InProcessComms comms("uSimCurrent");
  BOOST_REQUIRE(app.StartUp(
      "uSimCurrent", MissionFile::fromString(mission, (file.dir / "m.moos").string()), comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u);
  BOOST_TEST(app.fieldLoaded());
  comms.Connect();
  comms.Deliver("NAV_X", 1.0);
  comms.Deliver("NAV_Y", 1.0);
  app.Step();
  app.Step();
  BOOST_TEST(comms.PostedTo("DRIFT_VECTOR").empty());  // inactive: no drift posted
  BOOST_TEST(comms.PostedTo("USC_CFIELD_SUMMARY")[0].GetString() == "samples=1,radius=5");
}

BOOST_AUTO_TEST_CASE(vehicle_outside_the_field_gets_zero_drift) {
  StartedOnField run("radius = 5\n0,0,180,0.2\n");
  USimCurrent& app = run.app;
  InProcessComms& comms = run.comms;
  comms.Deliver("NAV_X", 1.0);
  comms.Deliver("NAV_Y", 0.0);
  app.Step();
  BOOST_TEST(comms.PostedTo("DRIFT_VECTOR").back().GetString() == "180, 0.2");
  comms.Deliver("NAV_X", 30.0);
  app.Step();
  BOOST_TEST(comms.PostedTo("DRIFT_VECTOR").back().GetString() == "0, 0");
}

BOOST_AUTO_TEST_CASE(bad_field_file_and_unknown_parameter_are_config_warnings) {
  FieldFile bad("0,0,90\n");
  USimCurrent app;
  InProcessComms comms("uSimCurrent");
  const std::string mission =
      missionWith("  current_field = " + bad.path() + "\n  current_feild = x\n");
  BOOST_REQUIRE(app.StartUp("uSimCurrent", MissionFile::fromString(mission, "c.moos"), comms));
  const std::string text = appcastText(app);
  BOOST_TEST(text.find("line 1: expected x, y, heading, magnitude") != std::string::npos, text);
  BOOST_TEST(text.find("holds no current samples") != std::string::npos, text);
  BOOST_TEST(text.find("current_feild") != std::string::npos, text);  // unknown parameter
}
