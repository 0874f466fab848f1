// The three obstacle apps through InProcessComms with the Bo-Alpha mission's blocks
// (m34_bo_alpha): no configuration warning, and their appcasts as the original's first ones
// (its shoreside log), line for line where the values are not random or times.
#include <boost/test/unit_test.hpp>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "AppUnitTest.h"
#include "MOOSTime.h"
#include "MissionFile.h"
#include "ObstacleMgr.h"
#include "UFldCollObDetect.h"
#include "UFldObstacleSim.h"

using moos::test::contains;
using moos::test::postedValues;

namespace {
// The block in a mission of its own, as a file would hold it.
MissionFile mission(const std::string& app, const std::string& block) {
  return MissionFile::fromString(moos::test::blockMission(app, block), "t.moos");
}

// The lines of the appcast's report body.
std::vector<std::string> bodyLines(AppCastingMOOSApp& app) {
  auto cast = app.MakeAppCast();
  BOOST_REQUIRE(cast);
  std::vector<std::string> lines;
  std::istringstream in(cast->getMessages());
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

const char* kObstacles =
    "# gen_obstacles --poly=30,-20:30,-140:120,-140:120,-20 --amt=5 --min_size=1 "
    "--max_size=6 --min_range=20 --meter\n"
    "region    = pts={30,-20:30,-140:120,-140:120,-20}\n"
    "min_range = 20\nmin_size  = 6\nmax_size  = 10\n"
    "poly = pts={107,-101:112,-106:112,-113:107,-118:100,-118:95,-113:95,-106:100,-101},"
    "label=ob_0\n"
    "poly = pts={50,-30:53,-33:53,-38:50,-42:45,-42:41,-38:41,-33:45,-30},label=ob_1\n"
    "poly = pts={82,-65:87,-70:87,-76:82,-81:76,-81:71,-76:71,-70:76,-65},label=ob_2\n"
    "poly = pts={59,-101:64,-105:64,-112:59,-116:53,-116:48,-112:48,-105:53,-101},label=ob_3\n"
    "poly = pts={107,-38:112,-43:112,-49:107,-54:100,-54:96,-49:96,-43:100,-38},label=ob_4\n";

struct TempObstacleFile {
  std::string path = "test_obstacle_apps_" + std::to_string(::getpid()) + ".txt";
  TempObstacleFile() { std::ofstream(path) << kObstacles; }
  ~TempObstacleFile() { std::remove(path.c_str()); }
};
}  // namespace

BOOST_AUTO_TEST_CASE(obstacle_sim_with_the_bo_alpha_block) {
  TempObstacleFile file;
  UFldObstacleSim app;
  InProcessComms comms("uFldObstacleSim", "shoreside");
  BOOST_REQUIRE(app.StartUp(
      "uFldObstacleSim",
      mission("uFldObstacleSim",
              "  AppTick = 1\n  CommsTick = 1\n  obstacle_file = " + file.path +
                  "\n  draw_region = true\n  region_edge_color = gray50\n"
                  "  poly_fill_color = invisible\n  poly_vert_color = green\n"
                  "  poly_edge_color = white\n  poly_vert_size = 2\n  poly_edge_size = 2\n"
                  "  min_duration = 400\n  max_duration = 500\n  refresh_interval = 200\n"
                  "  post_points = false\n  point_size = 4\n  reuse_ids = false\n"),
      comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, moos::test::configWarningText(app));
  comms.Connect();
  app.Step();
  BOOST_TEST(postedValues(comms, "PLOGGER_CMD") ==
                 std::vector<std::string>{"COPY_FILE_REQUEST = " + file.path},
             boost::test_tools::per_element());
  BOOST_TEST(postedValues(comms, "GIVEN_OBSTACLE").size() == 5u);
  const auto views = postedValues(comms, "VIEW_POLYGON");
  BOOST_REQUIRE(views.size() == 6u);
  // The original's posts (Bo-Alpha shoreside log, 8.17 s).
  BOOST_TEST(views[0] ==
             "pts={107,-101:112,-106:112,-113:107,-118:100,-118:95,-113:95,-106:100,-101},"
             "label=ob_0,label_color=invisible,edge_color=white,vertex_color=green,"
             "fill_color=invisible,vertex_size=2,edge_size=2,fill_transparency=0.15");
  BOOST_TEST(views[5] ==
             "pts={30,-20:30,-140:120,-140:120,-20},label=obs_region,edge_color=gray50,"
             "vertex_color=white");
  // Its first appcast, but for the random durations and the start time.
  const std::vector<std::string> original = {"================================",
                                             "Config (Obstacles) ",
                                             "  Obstacles: 5",
                                             "  MinRange:  20",
                                             "  MinSize:   6",
                                             "  MaxSize:   10",
                                             "  ReuseIDs:  false",
                                             "Config (Points)  ",
                                             "  Post Points:   false",
                                             "  Rate Points:   5",
                                             "Config (Duration)",
                                             "  Min Duration:  400.0",
                                             "  Max Duration:  500.0",
                                             "  Refresh Intrv: 200",
                                             "Config (Reset)   ",
                                             "  Reset Range:   10",
                                             "  Reset_Interv:  -1",
                                             "================================",
                                             "State (Obstacles)               ",
                                             "  Obstacles Posted: 1",
                                             "State (resetting)   ",
                                             "  Min Poly Range: -1",
                                             "  Reset Pending:  false",
                                             "  Newly Exited :  false",
                                             "<time>",
                                             "  Reset Total  :  0",
                                             "",
                                             "",
                                             "Obs   Obs       Points     Given",
                                             "Key   Duration  Published  Published",
                                             "----  --------  ---------  ---------"};
  const std::vector<std::string> ours = bodyLines(app);
  BOOST_REQUIRE(ours.size() >= original.size() + 5);
  for (size_t i = 0; i < original.size(); ++i)
    if (original[i] != "<time>") BOOST_TEST(ours[i] == original[i]);
  BOOST_TEST(ours[original.size()].rfind("ob_0  4", 0) == 0u);
  BOOST_TEST(ours[original.size()].find("     0          1") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(coll_ob_detect_with_the_bo_alpha_block) {
  UFldCollObDetect app;
  InProcessComms comms("uFldCollObDetect", "shoreside");
  BOOST_REQUIRE(app.StartUp(
      "uFldCollObDetect",
      mission("uFldCollObDetect",
              "  AppTick    = 2\n  CommsTick  = 2\n\n  collision_dist = 1\n"
              "  near_miss_dist = 5\n  encounter_dist = 14\n\n"
              "  encounter_flag = OB_TOTAL_ENCOUNTERS=$ENC_CNT\n"
              "  encounter_flag = OB_TOTAL_NEAR_MISSES=$MISS_CNT\n"
              "  encounter_flag = OB_TOTAL_COLLISIONS=$COLL_CNT\n"
              "  encounter_flag = OB_ENCOUNTER = $DIST\n"
              "  near_miss_flag = OB_NEAR_MISS = $DIST\n"
              "  collision_flag = OB_COLLISION = $DIST\n"
              "  near_miss_flag = OB_NEAR_MISS_FULL = vname=$VNAME,ob=$ID,dist=$DIST\n"
              "  collision_flag = OB_COLLISION_FULL = vname=$VNAME,ob=$ID,dist=$DIST\n"),
      comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, moos::test::configWarningText(app));
  comms.Connect();
  std::istringstream obstacles(kObstacles);
  std::string line;
  while (std::getline(obstacles, line))
    if (line.rfind("poly = ", 0) == 0)
      comms.Deliver("KNOWN_OBSTACLE", line.substr(7) + ",duration=450", "uFldObstacleSim");
  app.Step();
  const std::vector<std::string> original = {"============================================",
                                             "Configuration:                              ",
                                             "  Obstacles: 5",
                                             "  Collision Dist: 1",
                                             "  Near Miss Dist: 5",
                                             "  Encounter Dist: 14",
                                             "============================================",
                                             "State:                                  ",
                                             "  Total Encounters:  0",
                                             "  Total Near Misses: 0",
                                             "  Total Collisions:  0",
                                             "  Global Min Dist:   -1",
                                             "============================================",
                                             "Vehicle/Obstacle Curr Distances:            ",
                                             "============================================",
                                             "Thresh  Count  Total  Pct",
                                             "------  -----  -----  ---"};
  BOOST_TEST(bodyLines(app) == original, boost::test_tools::per_element());
  // ben passes ob_2 4.85 m off, as in the original's run.
  for (const char* report :
       {"NAME=ben,X=66.15,Y=-73,SPD=2,HDG=0", "NAME=ben,X=50,Y=-73,SPD=2,HDG=0"}) {
    comms.Deliver("NODE_REPORT", report, "uFldNodeComms");
    app.Step();
  }
  BOOST_TEST(postedValues(comms, "OB_NEAR_MISS_FULL") ==
                 std::vector<std::string>{"vname=ben,ob=ob_2,dist=4.85"},
             boost::test_tools::per_element());
  BOOST_TEST(contains(moos::test::appcastText(app), "near_miss: ben / ob_2 at 4.85 m"));
}

BOOST_AUTO_TEST_CASE(obstacle_mgr_with_the_bo_alpha_block) {
  ObstacleMgr app;
  InProcessComms comms("pObstacleMgr", "abe");
  BOOST_REQUIRE(app.StartUp("pObstacleMgr",
                            mission("pObstacleMgr",
                                    "  AppTick   = 4\n  CommsTick = 4\n\n"
                                    "  point_var = TRACKED_FEATURE\n\n"
                                    "  obstacles_color = invisible\n\n"
                                    "  post_view_polys = false\n\n"
                                    "  given_max_duration = 1000\n\n"
                                    "  general_alert = update_var=GEN_ALERT, alert_range=40000\n"),
                            comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, moos::test::configWarningText(app));
  comms.Connect();
  comms.Deliver("NAV_X", -10.0);
  comms.Deliver("NAV_Y", -30.0);
  comms.Deliver("GIVEN_OBSTACLE",
                std::string("pts={107,-38:112,-43:112,-49:107,-54:100,-54:96,-49:96,-43:100,-38},"
                            "label=ob_4,duration=420.38"),
                "uFldObstacleSim");
  comms.Deliver("OBM_ALERT_REQUEST",
                std::string("name=avd_ob_,update_var=OBSTACLE_ALERT,alert_range=15"), "pHelmIvP");
  app.Step();
  BOOST_TEST(postedValues(comms, "OBM_CONNECT") == std::vector<std::string>{"true"},
             boost::test_tools::per_element());
  // The original's GEN_ALERT (abe's log at 22.89 s); no OBSTACLE_ALERT at 106 m.
  BOOST_TEST(
      postedValues(comms, "GEN_ALERT") ==
          std::vector<std::string>{"name=gen_alert_ob_4#poly=pts={107,-38:112,-43:112,-49:"
                                   "107,-54:100,-54:96,-49:96,-43:100,-38},label=ob_4#id=ob_4"},
      boost::test_tools::per_element());
  BOOST_TEST(postedValues(comms, "OBSTACLE_ALERT").empty());
  const std::string cast = moos::test::appcastText(app);
  BOOST_TEST(contains(cast, "  alert_var:           OBSTACLE_ALERT"), cast);
  BOOST_TEST(contains(cast, "  Nav Position:      (-10,-30)"), cast);
  BOOST_TEST(contains(cast, "ob_4         n/a"), cast);
  // A refused GIVEN_OBSTACLE is a run warning.
  comms.Deliver("GIVEN_OBSTACLE", std::string("pts={1,1:2,1:2,2},label=x,duration=5000"), "x");
  app.Step();
  BOOST_TEST(app.GetAppCast().getRunWarningCount() == 1u);
}
