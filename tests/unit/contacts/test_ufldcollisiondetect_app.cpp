// uFldCollisionDetect through InProcessComms: Listing 97.75's block, a pass at 5 m rated a
// near miss (flags, UCD_REPORT, totals), conditions, and the appcast of Listing 97.76.
#include <boost/test/unit_test.hpp>

#include "AppUnitTest.h"
#include "MOOSTime.h"
#include "MissionFile.h"
#include "UFldCollisionDetect.h"

using moos::test::appcastText;
using moos::test::contains;
using moos::test::postedValues;

namespace {

const char* kListing75 =
    "  condition = DEPLOY_ALL = true\n  encounter_flag = ENCOUNTER = $CPA\n"
    "  collision_flag = COLLISION = $CPA\n  near_miss_flag = NEAR_MISS = "
    "vname1=$V1,vname2=$V2,cpa=$CPA\n"
    "  encounter_range = 10\n  near_miss_range = 6\n  collision_range = 3\n"
    "  ignore_group = alpha\n  reject_group = bravo\n  pulse_render = true\n  pulse_range = 20\n"
    "  pulse_duration = 10\n  report_all_encounters = true\n";

// abe east along y=0, ben west along y=5, meeting at x=0 after 25 steps.
void pass(UFldCollisionDetect& app, InProcessComms& comms) {
  for (int i = 0; i <= 50; ++i) {
    const double t = MOOSTime();
    comms.Deliver("NODE_REPORT", "NAME=abe,X=" + std::to_string(-50 + 2 * i) +
                                     ",Y=0,SPD=0,HDG=90,TIME=" + std::to_string(t));
    comms.Deliver("NODE_REPORT", "NAME=ben,X=" + std::to_string(50 - 2 * i) +
                                     ",Y=5,SPD=0,HDG=270,TIME=" + std::to_string(t));
    app.Step();
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_near_miss_while_deployed) {
  UFldCollisionDetect app;
  InProcessComms comms("uFldCollisionDetect", "shoreside");
  BOOST_REQUIRE(
      app.StartUp("uFldCollisionDetect",
                  MissionFile::fromString(
                      moos::test::blockMission("uFldCollisionDetect", kListing75), "s.moos"),
                  comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, appcastText(app));
  comms.Connect();
  BOOST_TEST(comms.Subscriptions().has("DEPLOY_ALL"));
  app.Step();
  BOOST_TEST(postedValues(comms, "COLLISION_DETECT_PARAMS")[0] ==
             "collision_range=3,near_miss_range=6,encounter_range=10");
  BOOST_TEST(postedValues(comms, "COLLISION_TOTAL")[0] == "0");
  // Not deployed: nothing is rated.
  pass(app, comms);
  BOOST_TEST(postedValues(comms, "ENCOUNTER").empty());
  comms.Deliver("DEPLOY_ALL", "true");
  pass(app, comms);
  BOOST_REQUIRE_EQUAL(comms.PostedTo("ENCOUNTER").size(), 1u);
  BOOST_TEST(comms.PostedTo("ENCOUNTER")[0].IsDouble());
  BOOST_TEST(comms.PostedTo("ENCOUNTER")[0].GetDouble() == 5.0);
  BOOST_TEST(postedValues(comms, "NEAR_MISS")[0] == "vname1=abe,vname2=ben,cpa=5");
  BOOST_TEST(postedValues(comms, "UCD_REPORT")[0] == "cpa=5,vname1=abe,vname2=ben,rank=near_miss");
  BOOST_TEST(postedValues(comms, "NEAR_MISS_TOTAL").back() == "1");
  BOOST_TEST(!postedValues(comms, "VIEW_RANGE_PULSE").empty());
  const std::string cast = appcastText(app);
  BOOST_TEST(contains(cast, "    encounter_dist: 10.00"), cast);
  BOOST_TEST(contains(cast, "    Active: true"), cast);
  BOOST_TEST(contains(cast, "    Total Encounters: 1"), cast);
  BOOST_TEST(contains(cast, "    Total Near Misses: 1"), cast);
  BOOST_TEST(contains(cast, "abe      1           1            0"), cast);
  BOOST_TEST(contains(cast, "abe::ben, cpa=5.00"), cast);
}

BOOST_AUTO_TEST_CASE(ranges_out_of_order_are_raised_with_a_warning) {
  UFldCollisionDetect app;
  InProcessComms comms("uFldCollisionDetect", "shoreside");
  BOOST_REQUIRE(app.StartUp(
      "uFldCollisionDetect",
      MissionFile::fromString(
          moos::test::blockMission("uFldCollisionDetect", "  encounter_range = 2\n"), "s.moos"),
      comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 1u, appcastText(app));
  BOOST_TEST(contains(appcastText(app), "encounter_range 2 is below near_miss_range"),
             appcastText(app));
}
