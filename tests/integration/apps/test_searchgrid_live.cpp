// pSearchGrid against a real MOOSDB at warp 10 (guide ch. 60): the grid goes out on
// VIEW_GRID at start, node reports count up the vehicle's cell (VIEW_GRID_DELTA), and
// PSG_GRID_RESET brings the grid back to its initial values.
#include <boost/test/unit_test.hpp>

#include "LiveMission.h"
#include "MOOSTime.h"
#include "TestProcess.h"
#include "XYFormatUtilsConvexGrid.h"

using namespace moos::test;

BOOST_AUTO_TEST_CASE(reports_count_up_cells_and_reset_clears_them) {
  constexpr double kWarp = 10;
  MOOSDBProcess db({"--moos_time_warp=10"}, "Community = alpha\n");
  SetMOOSTimeWarp(kWarp);
  LiveMission mission(db, kWarp,
                      "ProcessConfig = pSearchGrid\n{\n  AppTick = 4\n  CommsTick = 4\n"
                      "  grid_config = pts={-50,-40:-10,0:100,0:100,-100:50,-150:-50,-100}\n"
                      "  grid_config = cell_size=5, cell_vars=x:0:y:0:z:0\n"
                      "  grid_config = cell_min=x:0, cell_max=x:50\n}\n");
  Observer obs(db.port(), "grid_watch", {"VIEW_GRID", "VIEW_GRID_DELTA"});
  TestProcess app("pSearchGrid", {mission.path});
  BOOST_REQUIRE_MESSAGE(obs.waitFor([&] { return !obs.on("VIEW_GRID").empty(); }, 20),
                        app.errorOutput());
  const std::string empty = obs.on("VIEW_GRID")[0].GetString();
  BOOST_TEST(empty ==
             "pts={-50,-40:-10,0:100,0:100,-100:50,-150:-50,-100},cell_size=5,"
             "cell_vars=x:0:y:0:z:0,cell_min=x:0,cell_max=x:50,label=psg");

  BOOST_REQUIRE(waitSubscribed(db, "pSearchGrid", "NODE_REPORT_LOCAL", 10));
  // A vehicle sitting in cell 211 (the guide's example block), reported 5 times.
  for (int i = 0; i < 5; ++i)
    obs.client().notify("NODE_REPORT_LOCAL", "NAME=abe,X=-2,Y=-12,SPD=0,HDG=0,TYPE=kayak");
  BOOST_REQUIRE(obs.waitFor(
      [&] {
        return obs.latest("VIEW_GRID_DELTA") == "label=psg,cell=211:x:5:y:0:z:0" ||
               string2ConvexGrid(obs.latest("VIEW_GRID")).value(211, 0) == 5;
      },
      10));
  // Within kFullGridGap (5 s) the whole grid follows, with the count in it.
  BOOST_REQUIRE(obs.waitFor(
      [&] { return obs.latest("VIEW_GRID").find("cell=211:x:5,label=psg") != std::string::npos; },
      10));

  obs.client().notify("PSG_GRID_RESET", "");
  BOOST_REQUIRE(obs.waitForValue("VIEW_GRID", empty, 10));
}
