// The real Alpha mission's blocks for the three vehicle apps load without a single
// configuration warning (compatibility promise 2: real .moos files work unchanged).
#define BOOST_TEST_MODULE alpha_blocks
#include <boost/test/unit_test.hpp>

#include <cstdlib>

#include "InProcessComms.h"
#include "PMarinePID.h"
#include "PNodeReporter.h"
#include "USimMarine.h"

namespace {
MissionFile alphaMission() {
  const char* shared = std::getenv("MOOSIVP_SHARED");
  BOOST_REQUIRE_MESSAGE(shared, "MOOSIVP_SHARED not set");
  std::string error;
  auto file = MissionFile::load(std::string(shared) + "/fixtures/missions/s1_alpha/alpha.moos", error);
  BOOST_REQUIRE_MESSAGE(file, error);
  return *file;
}

template <typename App>
void checkClean(const std::string& name) {
  App app;
  InProcessComms comms(name, "alpha");
  BOOST_REQUIRE(app.StartUp(name, alphaMission(), comms));
  for (const std::string& w : app.GetAppCast().getConfigWarnings()) BOOST_TEST_MESSAGE(w);
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, name);
}
}  // namespace

BOOST_AUTO_TEST_CASE(usimmarinev22_block) { checkClean<USimMarine>("uSimMarineV22"); }
BOOST_AUTO_TEST_CASE(pmarinepidv22_block) { checkClean<PMarinePID>("pMarinePIDV22"); }
BOOST_AUTO_TEST_CASE(pnodereporter_block) { checkClean<PNodeReporter>("pNodeReporter"); }

BOOST_AUTO_TEST_CASE(simulator_takes_the_alpha_settings) {
  USimMarine app;
  InProcessComms comms("uSimMarineV22", "alpha");
  BOOST_REQUIRE(app.StartUp("uSimMarineV22", alphaMission(), comms));
  BOOST_TEST(app.prefix() == "NAV_");
  BOOST_TEST(app.model().params().turn_rate == 95.0);
  BOOST_TEST(app.model().params().turn_loss == 0.4);
  BOOST_TEST(app.model().state().y == -20.0);
  BOOST_TEST(app.model().state().heading == 180.0);
  BOOST_TEST(app.model().thrustMap().getSpeedValue(50) == 2.5);
}
