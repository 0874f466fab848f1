// pSearchGrid through InProcessComms: Listing 60.4's block, VIEW_GRID first, then
// VIEW_GRID_DELTA with the changed cells, PSG_GRID_RESET, and a bad grid named.
#include <boost/test/unit_test.hpp>

#include "AppUnitTest.h"
#include "InProcessComms.h"
#include "MissionFile.h"
#include "PSearchGrid.h"
#include "XYFormatUtilsConvexGrid.h"

using moos::test::contains;

namespace {

std::string mission(const std::string& block) {
  return moos::test::blockMission("pSearchGrid", block);
}

const char* kListing4 =
    "  AppTick    = 4\n  CommsTick = 4\n"
    "  GRID_CONFIG = pts={-50,-40:-10,0: 180,0: 180,-150: -50,-150}\n"
    "  GRID_CONFIG = cell_size=5\n  GRID_CONFIG = cell_vars=x:0:y:0:z:0\n"
    "  GRID_CONFIG = cell_min=x:0\n  GRID_CONFIG = cell_max=x:10\n"
    "  GRID_CONFIG = cell_min=y:0\n  GRID_CONFIG = cell_max=y:1000\n";

}  // namespace

BOOST_AUTO_TEST_CASE(listing_4_grid_counts_reports_and_posts_grid_then_deltas) {
  PSearchGrid app;
  InProcessComms comms("pSearchGrid", "alpha");
  BOOST_REQUIRE(
      app.StartUp("pSearchGrid", MissionFile::fromString(mission(kListing4), "g.moos"), comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, moos::test::appcastText(app));
  comms.Connect();
  for (const char* var : {"NODE_REPORT", "NODE_REPORT_LOCAL", "PSG_GRID_RESET"})
    BOOST_TEST(comms.Subscriptions().has(var), var);
  app.Step();
  BOOST_REQUIRE_EQUAL(comms.PostedTo("VIEW_GRID").size(), 1u);
  const std::string first = comms.PostedTo("VIEW_GRID")[0].GetString();
  BOOST_TEST(first.rfind("pts={-50,-40:-10,0:180,0:180,-150:-50,-150},cell_size=5,"
                         "cell_vars=x:0:y:0:z:0,cell_min=x:0,cell_min=y:0,cell_max=x:10,"
                         "cell_max=y:1000,label=psg",
                         0) == 0u,
             first);

  comms.Deliver("NODE_REPORT_LOCAL", "NAME=abe,X=12,Y=-31,SPD=1");
  comms.Deliver("NODE_REPORT", "NAME=ben,X=12.5,Y=-33,SPD=1");
  app.Step();
  const XYConvexGrid grid = string2ConvexGrid(first);
  const size_t cell = *grid.cellContaining(12, -31);
  BOOST_REQUIRE_EQUAL(comms.PostedTo("VIEW_GRID_DELTA").size(), 1u);
  BOOST_TEST(comms.PostedTo("VIEW_GRID_DELTA")[0].GetString() ==
             "label=psg,cell=" + std::to_string(cell) + ":x:2:y:0:z:0");
  BOOST_TEST(contains(moos::test::appcastText(app),
                      "Node reports:   2 (outside the grid: 0, unreadable: 0)"),
             moos::test::appcastText(app));
  app.Step();
  BOOST_TEST(comms.PostedTo("VIEW_GRID_DELTA").size() == 1u);  // nothing changed

  comms.Deliver("PSG_GRID_RESET", "");
  app.Step();
  BOOST_REQUIRE_EQUAL(comms.PostedTo("VIEW_GRID").size(), 2u);
  BOOST_TEST(!contains(comms.PostedTo("VIEW_GRID")[1].GetString(), "cell="));
  comms.Deliver("PSG_GRID_RESET", "w");
  app.Step();
  BOOST_TEST(contains(moos::test::appcastText(app), "PSG_GRID_RESET=w ignored"),
             moos::test::appcastText(app));
}

BOOST_AUTO_TEST_CASE(a_grid_that_cannot_be_built_is_a_config_warning) {
  PSearchGrid app;
  InProcessComms comms("pSearchGrid", "alpha");
  BOOST_REQUIRE(app.StartUp(
      "pSearchGrid",
      MissionFile::fromString(mission("  grid_config = pts={0,0:10,0:10,10}\n"), "b.moos"), comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 1u);
  BOOST_TEST(contains(moos::test::appcastText(app), "no grid from grid_config: no cell_size"),
             moos::test::appcastText(app));
  comms.Connect();
  app.Step();
  BOOST_TEST(comms.PostedTo("VIEW_GRID").empty());
}
