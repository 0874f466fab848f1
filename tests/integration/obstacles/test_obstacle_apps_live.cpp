// The obstacle chain with a real MOOSDB: uFldObstacleSim posts the file's obstacles,
// pObstacleMgr alerts on the one ownship comes near (once asked, as the helm's template
// asks), uFldCollObDetect rates a vehicle's pass; and gen_obstacles writes a field that
// uFldObstacleSim posts as it is.
#include <sys/wait.h>

#include <boost/test/unit_test.hpp>

#include "MOOSDBProcess.h"
#include "ObstacleFile.h"
#include "TempFile.h"
#include "TestProcess.h"
#include "WireTestClient.h"

using moos::test::MOOSDBProcess;
using moos::test::TempFile;
using moos::test::TestProcess;
using moos::test::WireTestClient;

namespace {
const char* kField =
    "# two obstacles\n"
    "region    = pts={30,-20:30,-140:120,-140:120,-20}\n"
    "min_range = 20\nmin_size  = 6\nmax_size  = 10\n"
    "poly = pts={59,-101:64,-105:64,-112:59,-116:53,-116:48,-112:48,-105:53,-101},label=ob_3\n"
    "poly = pts={107,-38:112,-43:112,-49:107,-54:100,-54:96,-49:96,-43:100,-38},label=ob_4\n";

std::string mission(int port, const std::string& obstacle_file) {
  return "ServerHost = 127.0.0.1\nServerPort = " + std::to_string(port) +
         "\nCommunity = shoreside\nTERM_REPORTING = false\n\n"
         "ProcessConfig = uFldObstacleSim\n{\n  AppTick = 10\n  CommsTick = 10\n"
         "  obstacle_file = " +
         obstacle_file +
         "\n  min_duration = 400\n  max_duration = 500\n}\n"
         "ProcessConfig = pObstacleMgr\n{\n  AppTick = 10\n  CommsTick = 10\n"
         "  given_max_duration = 1000\n}\n"
         "ProcessConfig = uFldCollObDetect\n{\n  AppTick = 10\n  CommsTick = 10\n"
         "  collision_dist = 1\n  near_miss_dist = 5\n  encounter_dist = 14\n"
         "  encounter_flag = OB_TOTAL_ENCOUNTERS=$ENC_CNT\n"
         "  near_miss_flag = OB_NEAR_MISS_FULL = vname=$VNAME,ob=$ID,dist=$DIST\n}\n";
}

size_t countKey(const std::vector<CMOOSMsg>& mail, const std::string& key) {
  size_t n = 0;
  for (const CMOOSMsg& m : mail) n += (m.GetKey() == key);
  return n;
}

auto keyIs(const std::string& key) {
  return [key](const CMOOSMsg& m) { return m.GetKey() == key; };
}
}  // namespace

BOOST_AUTO_TEST_CASE(simulator_manager_and_detector_work_together) {
  MOOSDBProcess db({}, "Community = shoreside\n");
  TempFile field{moos::test::writeTempFile(kField, ".txt")};
  TempFile moos{moos::test::writeTempFile(mission(db.port(), field.path), ".moos")};
  WireTestClient watch(db.port());
  watch.handshake("uWatch");
  for (const char* v :
       {"GIVEN_OBSTACLE", "KNOWN_OBSTACLE", "OBSTACLE_ALERT", "OBM_CONNECT", "UFOS_MIN_RNG",
        "OB_TOTAL_ENCOUNTERS", "OB_NEAR_MISS_FULL", "OBM_MIN_DIST_EVER", "OB_GLOBAL_MIN"})
    watch.registerVar(v);
  TestProcess mgr("pObstacleMgr", {moos.path});
  BOOST_REQUIRE_MESSAGE(!watch.collect(keyIs("OBM_CONNECT"), 15).empty(), mgr.errorOutput());
  TestProcess det("uFldCollObDetect", {moos.path});
  TestProcess sim("uFldObstacleSim", {moos.path});
  auto posted = watch.collect(
      [](const CMOOSMsg& m) {
        return m.GetKey() == "GIVEN_OBSTACLE" &&
               m.GetString().find("label=ob_4") != std::string::npos;
      },
      15);
  BOOST_REQUIRE_MESSAGE(countKey(posted, "GIVEN_OBSTACLE") == 2u, sim.errorOutput());
  BOOST_TEST(countKey(posted, "KNOWN_OBSTACLE") == 2u);
  for (const CMOOSMsg& m : posted) {
    if (m.GetKey() == "UFOS_MIN_RNG") BOOST_TEST(m.GetDouble() == 20);
    if (m.GetKey() == "GIVEN_OBSTACLE")
      BOOST_TEST(m.GetString().find(",duration=") != std::string::npos);
  }

  WireTestClient helm(db.port());
  helm.handshake("pHelmIvP");
  helm.notify("OBM_ALERT_REQUEST",
              std::string("name=avd_ob_,update_var=OBSTACLE_ALERT,alert_range=15"));
  // 38 m from ob_3: known (the least distance so far goes out) but not alerted.
  helm.notify("NAV_X", 10.0);
  helm.notify("NAV_Y", -108.5);
  auto far = watch.collect(keyIs("OBM_MIN_DIST_EVER"), 15);
  BOOST_REQUIRE(countKey(far, "OBM_MIN_DIST_EVER") == 1u);
  BOOST_TEST(countKey(far, "OBSTACLE_ALERT") == 0u);
  helm.notify("NAV_X", 40.0);  // 8 m
  auto near = watch.collect(keyIs("OBSTACLE_ALERT"), 15);
  BOOST_REQUIRE(countKey(near, "OBSTACLE_ALERT") == 1u);
  BOOST_TEST(near.back().GetString() ==
             "name=avd_ob_ob_3#poly=pts={59,-101:64,-105:64,-112:59,-116:53,-116:48,-112:48,-105:"
             "53,-101},label=ob_3#id=ob_3");

  // A vehicle passes 4 m west of ob_3 and leaves: a near miss, one encounter.
  WireTestClient shore_pshare(db.port());
  shore_pshare.handshake("pShare");
  shore_pshare.notify("NODE_REPORT", std::string("NAME=ben,X=44,Y=-108,SPD=2,HDG=0,TYPE=kayak"));
  // The detector has it 4 m off once the least distance ever drops to 4; the simulator,
  // hearing of a new vehicle, posts its obstacles again.
  bool closest = false, reposted = false;
  watch.collect(
      [&](const CMOOSMsg& m) {
        closest = closest || (m.GetKey() == "OB_GLOBAL_MIN" && m.GetDouble() == 4);
        reposted = reposted || (m.GetKey() == "KNOWN_OBSTACLE" &&
                                m.GetString().find("label=ob_4") != std::string::npos);
        return closest && reposted;
      },
      15);
  BOOST_REQUIRE(closest);
  BOOST_TEST(reposted);
  shore_pshare.notify("NODE_REPORT", std::string("NAME=ben,X=44,Y=-60,SPD=2,HDG=0,TYPE=kayak"));
  auto rated = watch.collect(keyIs("OB_TOTAL_ENCOUNTERS"), 15);
  BOOST_REQUIRE_MESSAGE(countKey(rated, "OB_TOTAL_ENCOUNTERS") == 1u, det.errorOutput());
  BOOST_TEST(rated.back().GetDouble() == 1);
  BOOST_REQUIRE(countKey(rated, "OB_NEAR_MISS_FULL") == 1u);
  for (const CMOOSMsg& m : rated)
    if (m.GetKey() == "OB_NEAR_MISS_FULL")
      BOOST_TEST(m.GetString() == "vname=ben,ob=ob_3,dist=4.00");
}

BOOST_AUTO_TEST_CASE(gen_obstacles_writes_a_field_the_simulator_posts) {
  TestProcess gen("gen_obstacles", {"--poly=0,0:0,-200:200,-200:200,0", "--amt=6", "--min_size=2",
                                    "--max_size=5", "--min_range=15", "--meter", "--seed=11"});
  auto st = gen.waitExit(15);
  BOOST_REQUIRE(st);
  BOOST_TEST((WIFEXITED(*st) && WEXITSTATUS(*st) == 0), gen.errorOutput());
  const ObstacleFileResult file = parseObstacleFile(gen.output());
  BOOST_TEST(file.errors.empty());
  BOOST_REQUIRE(file.field.obstacles.size() == 6u);
  BOOST_TEST(file.field.command.rfind("gen_obstacles --poly=0,0:0,-200:200,-200:200,0", 0) == 0);

  MOOSDBProcess db({}, "Community = shoreside\n");
  TempFile field{moos::test::writeTempFile(gen.output(), ".txt")};
  TempFile moos{moos::test::writeTempFile(mission(db.port(), field.path), ".moos")};
  WireTestClient watch(db.port());
  watch.handshake("uWatch");
  watch.registerVar("KNOWN_OBSTACLE");
  TestProcess sim("uFldObstacleSim", {moos.path});
  auto posted = watch.collect(
      [](const CMOOSMsg& m) { return m.GetString().find("label=ob_5") != std::string::npos; }, 15);
  BOOST_REQUIRE_MESSAGE(countKey(posted, "KNOWN_OBSTACLE") == 6u, sim.errorOutput());
  for (size_t i = 0; i < 6; ++i) {
    const std::string pts = file.field.obstacles[i].poly.get_spec_pts(5);
    BOOST_TEST(posted[i].GetString().rfind(pts + ",label=ob_" + std::to_string(i), 0) == 0);
  }
}

BOOST_AUTO_TEST_CASE(gen_obstacles_refuses_bad_arguments) {
  for (std::vector<std::string> args : {std::vector<std::string>{"--amt=3"},
                                        {"--poly=0,0:10,0:10,10:0,10", "--max_size=0.5"},
                                        {"--poly=0,0:10,0:10,10:0,10", "--bogus"}}) {
    TestProcess gen("gen_obstacles", args);
    auto st = gen.waitExit(15);
    BOOST_REQUIRE(st);
    BOOST_TEST((WIFEXITED(*st) && WEXITSTATUS(*st) == 1));
    BOOST_TEST(gen.errorOutput().rfind("gen_obstacles: ", 0) == 0u);
  }
}
