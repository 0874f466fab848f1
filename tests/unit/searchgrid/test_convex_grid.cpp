// The grid of users guide ch. 60: built from a convex polygon and a cell size, its cell
// variables, the VIEW_GRID string of 60.4.1 read and written back unchanged, and the counts
// pSearchGrid keeps from node reports.
#include <boost/test/unit_test.hpp>

#include "SearchGrid.h"
#include "XYFormatUtils.h"
#include "XYFormatUtilsConvexGrid.h"

namespace {
const std::string kViewGrid =
    "pts={-50,-40:-10,0:100,0:100,-100:50,-150:-50,-100},cell_size=5,"
    "cell_vars=x:0:y:0:z:0,cell_min=x:0,cell_max=x:50,cell=211:x:50,"
    "cell=212:x:50,cell=237:x:50,cell=238:x:50,label=psg";
}

// Section 60.4.1's VIEW_GRID: read, the four cells a 2x2 block around (0,-10), written back
// exactly.
BOOST_AUTO_TEST_CASE(the_guides_view_grid_round_trips) {
  std::string error;
  XYConvexGrid grid = string2ConvexGrid(kViewGrid, &error);
  BOOST_REQUIRE_MESSAGE(grid.valid(), error);
  BOOST_TEST(grid.get_label() == "psg");
  BOOST_TEST(grid.cellVars().size() == 3u);
  BOOST_TEST(*grid.cellContaining(-2, -12) == 211u);
  BOOST_TEST(*grid.cellContaining(-2, -7) == 212u);
  BOOST_TEST(*grid.cellContaining(2, -12) == 237u);
  BOOST_TEST(*grid.cellContaining(2, -7) == 238u);
  BOOST_TEST(grid.value(211, 0) == 50.0);
  BOOST_TEST(grid.value(211, 1) == 0.0);
  BOOST_TEST(grid.get_spec() == kViewGrid);
}

// Squares over the bounding box, those not touching the polygon dropped.
BOOST_AUTO_TEST_CASE(cells_cover_the_polygon_and_nothing_far_from_it) {
  XYConvexGrid grid;
  BOOST_REQUIRE(grid.initialize(string_to_poly("pts={0,0:20,0:0,20}"), 5));
  // The triangle's bounding box holds 16 cells; the 3 wholly beyond its hypotenuse are
  // dropped, the 3 touching it at a corner stay.
  BOOST_TEST(grid.size() == 13u);
  BOOST_TEST(grid.cellContaining(1, 1).has_value());
  BOOST_TEST(!grid.cellContaining(18, 18).has_value());
  BOOST_TEST(!grid.cellContaining(-1, 1).has_value());
  BOOST_TEST(grid.cellCorner(1).first == 0.0);
  BOOST_TEST(grid.cellCorner(1).second == 5.0);  // column by column
  XYConvexGrid bad;
  BOOST_TEST(!bad.initialize(string_to_poly("pts={0,0:20,0:0,20}"), 0));
}

BOOST_AUTO_TEST_CASE(values_are_clamped_and_reset_per_variable) {
  XYConvexGrid grid = string2ConvexGrid(
      "pts={0,0:10,0:10,10:0,10},cell_size=5,cell_vars=x:0:y:100,cell_min=x:0,cell_max=x:10");
  BOOST_REQUIRE(grid.valid());
  BOOST_TEST(grid.size() == 4u);
  BOOST_TEST(grid.value(0, 1) == 100.0);
  grid.addValue(0, 0, 25);
  BOOST_TEST(grid.value(0, 0) == 10.0);
  grid.addValue(0, 0, -30);
  BOOST_TEST(grid.value(0, 0) == 0.0);
  grid.setValue(3, 0, 4);
  grid.setValue(3, 1, 7);
  BOOST_TEST(grid.get_spec_cells({3}) == "label=,cell=3:x:4:y:7");
  grid.resetVar(1);
  BOOST_TEST(grid.value(3, 1) == 100.0);
  BOOST_TEST(grid.value(3, 0) == 4.0);
  grid.resetAll();
  BOOST_TEST(grid.value(3, 0) == 0.0);
}

BOOST_AUTO_TEST_CASE(bad_grid_strings_say_why) {
  std::string error;
  BOOST_TEST(!string2ConvexGrid("cell_size=5", &error).valid());
  BOOST_TEST(error == "no pts={...} polygon");
  BOOST_TEST(!string2ConvexGrid("pts={0,0:10,0:10,10}", &error).valid());
  BOOST_TEST(error == "no cell_size");
  BOOST_TEST(!string2ConvexGrid("pts={0,0:10,0:0,10:10,10},cell_size=2", &error).valid());
  BOOST_TEST(error.find("convex") != std::string::npos, error);
  BOOST_TEST(!string2ConvexGrid("pts={0,0:10,0:10,10},cell_size=2,cell_vars=x", &error).valid());
  BOOST_TEST(!string2ConvexGrid("pts={0,0:10,0:10,10},cell_size=2,cell_max=q:3", &error).valid());
  BOOST_TEST(error == "cell_max of unknown variable q");
  BOOST_TEST(!string2ConvexGrid("pts={0,0:10,0:10,10},cell_size=2,colour=red", &error).valid());
}

// Listing 60.4's block, its lines joined with commas; each report adds one to the cell of
// the vehicle's position.
BOOST_AUTO_TEST_CASE(node_reports_count_up_the_cells_they_fall_in) {
  SearchGrid search;
  for (const char* line :
       {"pts={-50,-40:-10,0: 180,0: 180,-150: -50,-150}", "cell_size=5", "cell_vars=x:0:y:0:z:0",
        "cell_min=x:0", "cell_max=x:10", "cell_min=y:0", "cell_max=y:1000"})
    search.addConfig(line);
  std::string error;
  BOOST_REQUIRE_MESSAGE(search.build(error), error);
  BOOST_TEST(search.grid().get_label() == "psg");
  for (int i = 0; i < 12; ++i) search.onNodeReport("NAME=abe,X=12,Y=-31,SPD=1,HDG=90");
  search.onNodeReport("{\"NAME\": \"ben\", \"X\": 100.5, \"Y\": -2}");
  search.onNodeReport("NAME=cal,X=500,Y=500");
  BOOST_TEST(!search.onNodeReport("NAME=dee,LAT=43.8"));
  BOOST_TEST(search.reports() == 3u + 12u - 1u);
  BOOST_TEST(search.reportsOutside() == 1u);
  const size_t abe = *search.grid().cellContaining(12, -31);
  BOOST_TEST(search.grid().value(abe, 0) == 10.0);  // cell_max
  const auto changed = search.takeChanges();
  BOOST_TEST(changed.size() == 2u);
  BOOST_TEST(search.takeChanges().empty());
  BOOST_TEST(!search.reset("w"));
  BOOST_TEST(search.reset("x"));
  BOOST_TEST(search.grid().value(abe, 0) == 0.0);
}

BOOST_AUTO_TEST_CASE(a_grid_without_cell_vars_counts_in_x) {
  SearchGrid search;
  search.addConfig("pts={0,0:10,0:10,10:0,10}, cell_size=5");
  std::string error;
  BOOST_REQUIRE(search.build(error));
  BOOST_TEST(search.grid().cellVars().at(0).name == "x");
  search.onNodeReport("NAME=a,X=1,Y=1");
  BOOST_TEST(search.grid().get_spec() ==
             "pts={0,0:10,0:10,10:0,10},cell_size=5,cell_vars=x:0,cell=0:x:1,label=psg");
}
