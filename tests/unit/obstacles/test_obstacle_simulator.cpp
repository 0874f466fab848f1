// uFldObstacleSim's logic: what it posts, when, and the points and reset modes.
#include <boost/test/unit_test.hpp>

#include "ObstacleSimulator.h"
#include "ObstacleSpec.h"
#include "XYFormatUtils.h"

namespace {
ObstacleField twoObstacles() {
  ObstacleFileResult r = parseObstacleFile(
      "# gen_obstacles --poly=0,0:0,-100:100,-100:100,0 --amt=2\n"
      "region    = pts={0,0:0,-100:100,-100:100,0}\n"
      "min_range = 10\nmin_size  = 3\nmax_size  = 5\n"
      "poly = pts={20,-20:25,-20:25,-25:20,-25},label=ob_0\n"
      "poly = pts={70,-70:75,-70:75,-75:70,-75},label=ob_1\n");
  BOOST_REQUIRE(r.errors.empty());
  return r.field;
}

std::vector<std::string> valuesOf(const Postings& posts, const std::string& var) {
  std::vector<std::string> out;
  for (const Posting& p : posts)
    if (p.var == var) out.push_back(p.is_double ? std::to_string(p.dval) : p.sval);
  return out;
}
}  // namespace

BOOST_AUTO_TEST_CASE(startup_asks_the_logger_for_the_file_and_posts_the_min_range) {
  ObstacleSimSettings s;
  s.obstacle_file = "obstacles.txt";
  ObstacleSimulator sim(s, twoObstacles(), 1);
  const Postings p = sim.startupPostings();
  BOOST_REQUIRE(p.size() == 2u);
  BOOST_TEST(p[0].var == "PLOGGER_CMD");
  BOOST_TEST(p[0].sval == "COPY_FILE_REQUEST = obstacles.txt");
  BOOST_TEST(p[1].var == "UFOS_MIN_RNG");
  BOOST_TEST(p[1].dval == 10);
}

BOOST_AUTO_TEST_CASE(first_iteration_posts_drawings_then_known_and_given_obstacles) {
  ObstacleSimSettings s;
  s.poly_style.edge_color = "white";
  s.poly_style.vertex_color = "green";
  s.poly_style.fill_color = "invisible";
  s.poly_style.vertex_size = 2;
  s.poly_style.edge_size = 2;
  s.min_duration = 400;
  s.max_duration = 500;
  ObstacleSimulator sim(s, twoObstacles(), 1);
  const Postings p = sim.iterate(100);
  std::vector<std::string> order;
  for (const Posting& x : p) order.push_back(x.var);
  BOOST_TEST(order == (std::vector<std::string>{"VIEW_POLYGON", "VIEW_POLYGON", "VIEW_POLYGON",
                                                "KNOWN_OBSTACLE", "GIVEN_OBSTACLE",
                                                "KNOWN_OBSTACLE", "GIVEN_OBSTACLE"}),
             boost::test_tools::per_element());
  BOOST_TEST(p[0].sval ==
             "pts={20,-20:25,-20:25,-25:20,-25},label=ob_0,label_color=invisible,"
             "edge_color=white,vertex_color=green,fill_color=invisible,vertex_size=2,"
             "edge_size=2,fill_transparency=0.15");
  BOOST_TEST(p[2].sval ==
             "pts={0,0:0,-100:100,-100:100,0},label=obs_region,edge_color=gray50,"
             "vertex_color=white");
  auto given = parseObstacleSpec(p[4].sval);
  BOOST_REQUIRE(given);
  BOOST_TEST(given->label() == "ob_0");
  BOOST_TEST(given->duration >= 400);
  BOOST_TEST(given->duration <= 500);
  BOOST_TEST(p[3].sval == p[4].sval);
  // Nothing more until something asks.
  BOOST_TEST(sim.iterate(101).empty());
  // A vehicle heard from the first time gets everything again, with the same durations.
  BOOST_TEST(sim.handleNodeReport("NAME=abe,X=-10,Y=-30,SPD=0,HDG=180,COLOR=yellow"));
  const Postings again = sim.iterate(102);
  BOOST_TEST(valuesOf(again, "GIVEN_OBSTACLE")[0] == p[4].sval);
  BOOST_TEST(sim.handleNodeReport("NAME=abe,X=-11,Y=-30,SPD=0,HDG=180"));
  BOOST_TEST(sim.iterate(103).empty());
  BOOST_TEST(sim.obstacles()[0].given_posted == 2u);
}

BOOST_AUTO_TEST_CASE(refresh_interval_reposts) {
  ObstacleSimSettings s;
  s.refresh_interval = 200;
  s.post_visuals = false;
  ObstacleSimulator sim(s, twoObstacles(), 1);
  BOOST_TEST(valuesOf(sim.iterate(0), "GIVEN_OBSTACLE").size() == 2u);
  BOOST_TEST(sim.iterate(199).empty());
  const Postings p = sim.iterate(200);
  BOOST_TEST(valuesOf(p, "GIVEN_OBSTACLE").size() == 2u);
  BOOST_TEST(valuesOf(p, "VIEW_POLYGON").empty());
}

BOOST_AUTO_TEST_CASE(points_mode_sends_each_vehicle_line_of_sight_edge_points_in_range) {
  ObstacleSimSettings s;
  s.post_points = true;
  s.rate_points = 5;
  s.sensor_range = 30;
  ObstacleSimulator sim(s, twoObstacles(), 3);
  BOOST_TEST(sim.handleNodeReport("NAME=abe,X=0,Y=-22,SPD=0,HDG=0,COLOR=yellow"));
  const Postings p = sim.iterate(0);
  BOOST_TEST(valuesOf(p, "GIVEN_OBSTACLE").empty());  // points instead
  BOOST_TEST(valuesOf(p, "KNOWN_OBSTACLE").size() == 2u);
  const auto pts = valuesOf(p, "TRACKED_FEATURE_ABE");
  BOOST_REQUIRE(pts.size() == 5u);  // ob_0 only: ob_1 is out of sensor range
  const XYPolygon ob0 = string_to_poly("pts={20,-20:25,-20:25,-25:20,-25}");
  for (const std::string& pt : pts) {
    BOOST_TEST(pt.find(",key=ob_0") != std::string::npos);
    const XYPoint xy = string_to_point(pt.substr(0, pt.find(",key")));
    // On the edge facing the vehicle (x = 20).
    BOOST_TEST(xy.x() == 20, boost::test_tools::tolerance(1e-6));
    BOOST_TEST(ob0.dist_to_poly(xy.x(), xy.y()) == 0);
  }
  const auto views = valuesOf(p, "VIEW_POINT");
  BOOST_REQUIRE(views.size() == 5u);
  BOOST_TEST(views[0].find("vertex_color=yellow") != std::string::npos);
  BOOST_TEST(sim.obstacles()[0].points_posted == 5u);
}

BOOST_AUTO_TEST_CASE(reset_waits_for_every_vehicle_to_clear_the_region) {
  ObstacleSimSettings s;
  s.reset_interval = 100;
  s.reset_range = 10;
  s.reuse_ids = false;
  ObstacleSimulator sim(s, twoObstacles(), 5);
  sim.handleNodeReport("NAME=abe,X=50,Y=-50,SPD=0,HDG=0");
  sim.iterate(0);
  BOOST_TEST(!sim.resetPending());
  sim.iterate(100);
  BOOST_TEST(sim.resetPending());
  BOOST_TEST(sim.resetTotal() == 0u);
  sim.handleNodeReport("NAME=abe,X=-5,Y=-50,SPD=0,HDG=0");  // outside, but within 10 m
  sim.iterate(101);
  BOOST_TEST(sim.resetTotal() == 0u);
  sim.handleNodeReport("NAME=abe,X=-20,Y=-50,SPD=0,HDG=0");
  const Postings p = sim.iterate(102);
  BOOST_TEST(sim.resetTotal() == 1u);
  BOOST_TEST(!sim.resetPending());
  // The old drawings are erased, the new field has new labels (reuse_ids = false).
  const auto views = valuesOf(p, "VIEW_POLYGON");
  BOOST_TEST(views[0] == "pts={0,0:9,0:0,9},active=false,label=ob_0");
  BOOST_TEST(sim.obstacles().size() == 2u);
  BOOST_TEST(sim.obstacles()[0].spec.label() == "ob_2");
  BOOST_TEST(valuesOf(p, "GIVEN_OBSTACLE").size() == 2u);
  // UFOS_RESET asks for another at once.
  sim.requestReset();
  sim.iterate(103);
  BOOST_TEST(sim.resetTotal() == 2u);
}

BOOST_AUTO_TEST_CASE(drifting_obstacles_move_and_are_posted_again) {
  ObstacleSimSettings s;
  s.post_visuals = false;
  s.drift_heading = 90;  // east
  s.drift_speed = 0.2;
  ObstacleSimulator sim(s, twoObstacles(), 1);
  BOOST_TEST(valuesOf(sim.iterate(0), "GIVEN_OBSTACLE").size() == 2u);
  BOOST_TEST(sim.iterate(2).empty());                             // 0.4 m: not yet
  const auto moved = valuesOf(sim.iterate(3), "GIVEN_OBSTACLE");  // 0.6 m
  BOOST_REQUIRE(moved.size() == 2u);
  BOOST_TEST(moved[0].rfind("pts={20.6,-20:25.6,-20:", 0) == 0u, moved[0]);
  BOOST_TEST(sim.handleDrift("180, 1"));
  BOOST_TEST(!sim.handleDrift("south"));
  const auto south = valuesOf(sim.iterate(4), "GIVEN_OBSTACLE");
  BOOST_REQUIRE(south.size() == 2u);
  BOOST_TEST(south[0].rfind("pts={20.6,-21:25.6,-21:", 0) == 0u, south[0]);
}
