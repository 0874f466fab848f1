// The real missions' blocks (Alpha, Bravo, Charlie, Delta) for the three vehicle apps load
// without a single configuration warning (compatibility promise 2: real .moos files work
// unchanged).
#include <boost/test/unit_test.hpp>
#include <cstdlib>

#include "InProcessComms.h"
#include "PMarinePID.h"
#include "PNodeReporter.h"
#include "USimMarine.h"

namespace {
MissionFile fixtureMission(const std::string& rel) {
  const char* shared = std::getenv("MOOSIVP_SHARED");
  BOOST_REQUIRE_MESSAGE(shared, "MOOSIVP_SHARED not set");
  std::string error;
  auto file = MissionFile::load(std::string(shared) + "/fixtures/missions/" + rel, error);
  BOOST_REQUIRE_MESSAGE(file, error);
  return *file;
}
MissionFile alphaMission() { return fixtureMission("s1_alpha/alpha.moos"); }

const char* kMissions[] = {"s1_alpha/alpha.moos", "s2_bravo/bravo.moos", "s3_charlie/charlie.moos",
                           "s4_delta/delta.moos"};

template <typename App>
void checkClean(const std::vector<std::string>& names) {
  for (const char* mission : kMissions)
    for (const std::string& name : names) {
      if (!fixtureMission(mission).hasBlock(name)) continue;
      App app;
      InProcessComms comms(name, "alpha");
      BOOST_REQUIRE(app.StartUp(name, fixtureMission(mission), comms));
      for (const std::string& w : app.GetAppCast().getConfigWarnings()) BOOST_TEST_MESSAGE(w);
      BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, mission << " " << name);
    }
}
}  // namespace

BOOST_AUTO_TEST_CASE(simulator_blocks) { checkClean<USimMarine>({"uSimMarineV22", "uSimMarine"}); }
BOOST_AUTO_TEST_CASE(pid_blocks) { checkClean<PMarinePID>({"pMarinePIDV22", "pMarinePID"}); }
BOOST_AUTO_TEST_CASE(node_reporter_blocks) { checkClean<PNodeReporter>({"pNodeReporter"}); }

BOOST_AUTO_TEST_CASE(charlie_ground_truth_reports) {
  // charlie: the simulator runs dual_state, pNodeReporter reports NAV_GT as a second node.
  USimMarine sim;
  InProcessComms sim_comms("uSimMarine", "charlie");
  BOOST_REQUIRE(sim.StartUp("uSimMarine", fixtureMission("s3_charlie/charlie.moos"), sim_comms));
  sim_comms.Connect();
  sim.Step();
  BOOST_TEST(!sim_comms.PostedTo("NAV_GT_X").empty());
  BOOST_TEST(sim_comms.PostedTo("NAV_GT_Y").back().GetDouble() == -10.0);

  PNodeReporter pnr;
  InProcessComms comms("pNodeReporter", "charlie");
  BOOST_REQUIRE(pnr.StartUp("pNodeReporter", fixtureMission("s3_charlie/charlie.moos"), comms));
  comms.Connect();
  for (const char* v : {"NAV_X", "NAV_Y", "NAV_GT_X", "NAV_GT_Y"}) comms.Deliver(v, 1.0);
  pnr.Step();
  auto reports = comms.PostedTo("NODE_REPORT_LOCAL");
  BOOST_REQUIRE(reports.size() == 2u);
  BOOST_TEST(reports[0].GetString().find("GROUP=normal") != std::string::npos);
  BOOST_TEST(reports[1].GetString().find("_GT,") != std::string::npos);
  BOOST_TEST(reports[1].GetString().find("GROUP=gnd_truth") != std::string::npos);
}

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
