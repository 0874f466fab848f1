// uFldCollObDetect's logic: encounters rated when the vehicle moves off, with the Bo-Alpha
// mission's flags, posted in the order the original's log shows.
#include <boost/test/unit_test.hpp>

#include "ObstacleEncounters.h"

namespace {
ObstacleEncounters boAlphaDetector() {
  ObstacleEncounterSettings s;
  s.collision_dist = 1;
  s.near_miss_dist = 5;
  s.encounter_dist = 14;
  for (const char* f : {"OB_TOTAL_ENCOUNTERS=$ENC_CNT", "OB_TOTAL_NEAR_MISSES=$MISS_CNT",
                        "OB_TOTAL_COLLISIONS=$COLL_CNT", "OB_ENCOUNTER = $DIST"})
    s.encounter_flags.push_back(*MissionFlag::parse(f));
  for (const char* f :
       {"OB_NEAR_MISS = $DIST", "OB_NEAR_MISS_FULL = vname=$VNAME,ob=$ID,dist=$DIST"})
    s.near_miss_flags.push_back(*MissionFlag::parse(f));
  for (const char* f :
       {"OB_COLLISION = $DIST", "OB_COLLISION_FULL = vname=$VNAME,ob=$ID,dist=$DIST"})
    s.collision_flags.push_back(*MissionFlag::parse(f));
  ObstacleEncounters d(s);
  BOOST_REQUIRE(d.handleKnownObstacle("pts={0,0:10,0:10,-10:0,-10},label=ob_2,duration=400", 0));
  return d;
}

void at(ObstacleEncounters& d, double x, double y) {
  BOOST_REQUIRE(d.handleNodeReport("NAME=ben,X=" + std::to_string(x) + ",Y=" + std::to_string(y) +
                                   ",SPD=2,HDG=90"));
}
}  // namespace

BOOST_AUTO_TEST_CASE(a_near_miss_is_rated_when_the_vehicle_moves_off) {
  ObstacleEncounters d = boAlphaDetector();
  at(d, -30, -5);
  Postings p = d.iterate(1);
  BOOST_REQUIRE(p.size() == 1u);
  BOOST_TEST(p[0].var == "OB_GLOBAL_MIN");
  BOOST_TEST(p[0].dval == 30);
  for (double x : {-10.0, -4.85, -8.0}) {
    at(d, x, -5);
    for (const Posting& q : d.iterate(2)) BOOST_TEST(q.var == "OB_GLOBAL_MIN");
  }
  at(d, -14.5, -5);
  p = d.iterate(3);
  std::vector<std::string> vars;
  for (const Posting& q : p) vars.push_back(q.var);
  BOOST_TEST(vars == (std::vector<std::string>{"OB_NEAR_MISS_FULL", "OB_NEAR_MISS", "OB_ENCOUNTER",
                                               "OB_TOTAL_COLLISIONS", "OB_TOTAL_NEAR_MISSES",
                                               "OB_TOTAL_ENCOUNTERS"}),
             boost::test_tools::per_element());
  BOOST_TEST(p[0].sval == "vname=ben,ob=ob_2,dist=4.85");
  BOOST_TEST(p[1].is_double);
  BOOST_TEST(p[1].dval == 4.85, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(p[5].dval == 1);
  BOOST_TEST(d.nearMisses() == 1u);
  BOOST_TEST(d.globalMin() == 4.85, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(plain_encounters_and_collisions) {
  ObstacleEncounters d = boAlphaDetector();
  at(d, -9, -5);
  d.iterate(1);
  at(d, -20, -5);
  Postings p = d.iterate(2);
  BOOST_TEST(p.size() == 4u);  // the encounter flags only
  BOOST_TEST(d.encounters() == 1u);
  BOOST_TEST(d.nearMisses() == 0u);
  at(d, 5, -5);  // inside the obstacle
  d.iterate(3);
  at(d, 5, 20);
  p = d.iterate(4);
  BOOST_TEST(p.front().var == "OB_COLLISION_FULL");
  BOOST_TEST(p.front().sval == "vname=ben,ob=ob_2,dist=0.00");
  BOOST_TEST(d.collisions() == 1u);
  BOOST_TEST(d.encounters() == 2u);
  BOOST_REQUIRE(d.history().size() == 2u);
  BOOST_TEST(d.history()[1].rank == "collision");
}

BOOST_AUTO_TEST_CASE(an_expiring_obstacle_ends_its_encounters) {
  ObstacleEncounters d = boAlphaDetector();
  at(d, -3, -5);
  d.iterate(1);
  BOOST_TEST(d.currentEncounters().size() == 1u);
  d.iterate(401);
  BOOST_TEST(d.encounters() == 1u);
  BOOST_TEST(d.nearMisses() == 1u);
  BOOST_TEST(d.obstacleCount() == 0u);
}
