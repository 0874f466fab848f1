// uLoadWatch against a real MOOSDB at warp 10 (guide ch. 51): an app that falls behind
// (a client posting PFOOBAR_ITER_GAP = 3 against a threshold of 2) gets LOAD_WARNING and
// the ULW_BREACH variables after its first, forgiven offense; the apps' own reports (its
// ULOADWATCH_ITER_GAP) show in its appcast table.
#include <boost/test/unit_test.hpp>
#include <regex>

#include "LiveMission.h"
#include "MOOSTime.h"
#include "TestProcess.h"

using namespace moos::test;

BOOST_AUTO_TEST_CASE(a_lagging_app_is_warned_about_after_its_forgiven_offense) {
  constexpr double kWarp = 10;
  MOOSDBProcess db({"--moos_time_warp=10"}, "Community = alpha\n");
  SetMOOSTimeWarp(kWarp);
  LiveMission mission(db, kWarp,
                      "ProcessConfig = uLoadWatch\n{\n  AppTick = 4\n  CommsTick = 4\n"
                      "  thresh = app=pFooBar, gapthresh=2\n  thresh = app=any, gapthresh=5\n"
                      "  breach_trigger = 1\n}\n");
  Observer obs(db.port(), "load_watch",
               {"LOAD_WARNING", "ULW_BREACH", "ULW_BREACH_COUNT", "ULW_BREACH_LIST", "APPCAST"});
  TestProcess app("uLoadWatch", {mission.path});
  BOOST_REQUIRE(obs.waitForValue("ULW_BREACH_COUNT", "0", 20));

  obs.client().notify("PFOOBAR_ITER_GAP", 3.0);  // forgiven
  obs.client().notify("PFOOBAR_ITER_GAP", 1.0);
  obs.client().notify("PFOOBAR_ITER_LEN", 0.5);
  BOOST_TEST(!obs.waitFor([&] { return !obs.on("LOAD_WARNING").empty(); }, 1.0));
  obs.client().notify("PFOOBAR_ITER_GAP", 3.0);
  BOOST_REQUIRE(obs.waitForValue("LOAD_WARNING", "PFOOBAR ITER_GAP 3 over thresh 2", 10));
  BOOST_REQUIRE(obs.waitForValue("ULW_BREACH_COUNT", "1", 10));
  // Posted in the same iteration as the count, maybe after it.
  BOOST_TEST(obs.waitForValue("ULW_BREACH", "true", 10));
  BOOST_TEST(obs.waitForValue("ULW_BREACH_LIST", "PFOOBAR", 10));

  obs.client().notify("APPCAST_REQ", "node=alpha,app=uLoadWatch,duration=30,key=t,thresh=any");
  BOOST_REQUIRE(obs.waitFor(
      [&] {
        const std::string cast = obs.latest("APPCAST");
        static const std::regex row("PFOOBAR +2\\.33 +3\\.00 +0\\.50 +0\\.50");
        return std::regex_search(cast, row) && cast.find("ULOADWATCH ") != std::string::npos;
      },
      10));
}
