// uTimerScript on the real Charlie and Delta mission files (../shared/fixtures): their
// scripts as shipped are accepted and post as the missions expect.
#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <regex>

#include "AppUnitTest.h"
#include "InProcessComms.h"
#include "MissionFile.h"
#include "UTimerScript.h"

using moos::test::appcastText;

namespace {

std::string allWarnings(UTimerScript& app) {
  std::string text;
  for (const std::string& w : app.GetAppCast().getConfigWarnings()) text += w + "\n";
  return text;
}

std::optional<MissionFile> fixture(const std::string& path) {
  const char* shared = std::getenv("MOOSIVP_SHARED");
  BOOST_REQUIRE(shared);
  std::string error;
  auto file = MissionFile::load(std::string(shared) + "/fixtures/missions/" + path, error);
  BOOST_REQUIRE_MESSAGE(file, error);
  return file;
}

}  // namespace

// s3_charlie's wind-gust script as shipped: accepted, held until WIND_GUSTS is true.
BOOST_AUTO_TEST_CASE(charlie_block_is_accepted_and_gusts_once_winds_blow) {
  UTimerScript app;
  InProcessComms comms("uTimerScript", "charlie");
  BOOST_REQUIRE(app.StartUp("uTimerScript", *fixture("s3_charlie/charlie.moos"), comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, allWarnings(app));
  BOOST_TEST(app.script()->size() == 10u);
  BOOST_TEST(app.script()->randomVars().size() == 2u);
  comms.Connect();
  app.Step();
  BOOST_TEST(comms.Subscriptions().has("WIND_GUSTS"));
  BOOST_TEST(comms.Subscriptions().has("UTS_PAUSE"));
  BOOST_TEST(comms.Subscriptions().has("UTS_RESET"));
  BOOST_TEST(comms.Subscriptions().has("UTS_FORWARD"));
  BOOST_TEST(comms.Subscriptions().has("UTS_NEXT"));
  BOOST_TEST(comms.Subscriptions().has("EXITED_NORMALLY"));
  comms.Deliver("UTS_FORWARD", 0.0);  // over delay_start = 30 to the first gust
  app.Step();
  BOOST_TEST(comms.PostedTo("DRIFT_VECTOR_ADD").empty());  // conditions unmet: held
  BOOST_REQUIRE(!comms.PostedTo("UTS_STATUS").empty());
  BOOST_TEST(comms.PostedTo("UTS_STATUS").back().GetString().find("conditions_ok=false") !=
             std::string::npos);

  comms.Deliver("WIND_GUSTS", "true");
  app.Step();
  const auto drift = comms.PostedTo("DRIFT_VECTOR_ADD");
  BOOST_REQUIRE(drift.size() == 1u);
  BOOST_TEST(drift[0].IsString());
  const std::string value = drift[0].GetString();
  std::smatch m;
  BOOST_REQUIRE_MESSAGE(std::regex_match(value, m, std::regex(R"(([0-9.]+),([0-9.]+))")), value);
  const double angle = std::stod(m[1]), mag = std::stod(m[2]);
  BOOST_TEST((angle >= 0 && angle <= 359));
  BOOST_TEST((mag >= 0.3 - 1e-9 && mag <= 0.7 + 1e-9));  // MAG in [1.5,3.5] times 0.2
  const std::string text = appcastText(app);
  BOOST_TEST(text.find("Elements: 10(0)") != std::string::npos, text);
  BOOST_TEST(text.find("ANG        uniform   0       359     key=at_reset") != std::string::npos,
             text);
  BOOST_TEST(text.find("DRIFT_VECTOR_ADD = " + value) != std::string::npos, text);
}

// s4_delta's GPS script as shipped: accepted; posts RCVD_0 once the vehicle is up long enough.
BOOST_AUTO_TEST_CASE(delta_block_is_accepted_and_posts_on_the_surface) {
  UTimerScript app;
  InProcessComms comms("uTimerScript", "henry");
  BOOST_REQUIRE(app.StartUp("uTimerScript", *fixture("s4_delta/delta.moos"), comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, allWarnings(app));
  comms.Connect();
  app.Step();
  BOOST_TEST(comms.Subscriptions().has("TIME_AT_SURFACE"));
  comms.Deliver("TIME_AT_SURFACE", 5.0);
  app.Step();
  comms.Deliver("UTS_NEXT", "next");
  app.Step();
  const auto gps = comms.PostedTo("GPS_UPDATE_RECEIVED");
  BOOST_REQUIRE(gps.size() == 1u);
  BOOST_TEST(gps[0].GetString() == "RCVD_0");
  BOOST_TEST(comms.PostedTo("UTS_STATUS").back().GetString().find("name=GPS_SCRIPT") == 0u);
}
