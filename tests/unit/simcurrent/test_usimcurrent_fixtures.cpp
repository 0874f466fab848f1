// uSimCurrent on the real s2_bravo mission file (../shared/fixtures).
#include <boost/test/unit_test.hpp>
#include <cstdlib>

#include "AppUnitTest.h"
#include "InProcessComms.h"
#include "MissionFile.h"
#include "USimCurrent.h"

using moos::test::appcastText;

BOOST_AUTO_TEST_CASE(missing_field_file_of_the_shipped_bravo_is_a_config_warning) {
  // The s2_bravo mission as shipped: its bravo.cfd is not among the fixtures.
  const char* shared = std::getenv("MOOSIVP_SHARED");
  BOOST_REQUIRE(shared);
  std::string error;
  auto mission =
      MissionFile::load(std::string(shared) + "/fixtures/missions/s2_bravo/bravo.moos", error);
  BOOST_REQUIRE_MESSAGE(mission, error);
  USimCurrent app;
  InProcessComms comms("uSimCurrent");
  BOOST_REQUIRE(app.StartUp("uSimCurrent", *mission, comms));
  BOOST_TEST(!app.fieldLoaded());
  const std::string text = appcastText(app);
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 1u, text);
  BOOST_TEST(text.find("current_field file not found: bravo.cfd") != std::string::npos, text);
  comms.Connect();
  comms.Deliver("NAV_X", 1.0);
  comms.Deliver("NAV_Y", 1.0);
  app.Step();
  BOOST_TEST(comms.PostedTo("DRIFT_VECTOR").empty());
  BOOST_TEST(comms.PostedTo("USC_CFIELD_SUMMARY").empty());
}
