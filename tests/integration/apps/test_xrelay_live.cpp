// The guide's first example (4.8, xrelay.moos) at warp 10: two pXRelay processes under the
// aliases pXRelay_APPLES and pXRelay_PEARS, seeded with APPLES=1 as uPokeDB would, pass the
// counter back and forth: each posts 1, 2, 3... with no gap, iterating at about AppTick
// (25 Hz of MOOS time) and posting at most once per iteration. (The guide expects at most
// half the iterate rate; with mail delivered as it arrives a round trip fits in one
// iteration period, so posts come at up to the iterate rate: docs/pxrelay.md.)
#include <boost/test/unit_test.hpp>

#include "LiveMission.h"
#include "MOOSTime.h"
#include "TestProcess.h"

using namespace moos::test;

namespace {
const char* kBlocks =
    "ProcessConfig = pXRelay_APPLES\n{\n  AppTick      = 25\n  CommsTick   = 25\n\n"
    "  OUTGOING_VAR  = APPLES\n  INCOMING_VAR = PEARS\n}\n\n"
    "ProcessConfig = pXRelay_PEARS\n{\n  AppTick      = 25\n  CommsTick   = 25\n\n"
    "  INCOMING_VAR  = APPLES\n  OUTGOING_VAR = PEARS\n}\n";

void checkCounts(const std::vector<CMOOSMsg>& posts, const std::string& var) {
  for (size_t i = 0; i < posts.size(); ++i)
    BOOST_TEST_REQUIRE(posts[i].GetDouble() == double(i + 1), var << " post " << i);
}
}  // namespace

BOOST_AUTO_TEST_CASE(two_relays_pass_a_counter_back_and_forth) {
  constexpr double kWarp = 10;
  MOOSDBProcess db({"--moos_time_warp=10"}, "Community = xrelay\n");
  SetMOOSTimeWarp(kWarp);
  LiveMission mission(db, kWarp, kBlocks);
  Observer obs(db.port(), "uXMS_relay",
               {"APPLES", "PEARS", "APPLES_ITER_HZ", "PEARS_ITER_HZ", "APPLES_POST_HZ",
                "PEARS_POST_HZ", "DB_CLIENTS"});
  TestProcess apples("pXRelay", {mission.path, "pXRelay_APPLES"});
  TestProcess pears("pXRelay", {mission.path, "pXRelay_PEARS"});
  // Both iterate (the only thing changing before the seed, Listing 4.1) and are connected.
  BOOST_REQUIRE(obs.waitFor(
      [&] {
        const std::string clients = obs.latest("DB_CLIENTS");
        return !obs.on("APPLES_ITER_HZ").empty() && !obs.on("PEARS_ITER_HZ").empty() &&
               clients.find("pXRelay_APPLES") != std::string::npos &&
               clients.find("pXRelay_PEARS") != std::string::npos;
      },
      20));
  BOOST_TEST(obs.on("PEARS").empty());

  obs.client().notify("APPLES", 1.0);  // uPokeDB xrelay.moos APPLES=1
  BOOST_REQUIRE(obs.waitFor(
      [&] { return obs.on("APPLES").size() >= 101 && obs.on("PEARS").size() >= 100; }, 60));
  std::vector<CMOOSMsg> apples_posts;
  for (const CMOOSMsg& m : obs.on("APPLES"))
    if (m.GetSource() == "pXRelay_APPLES") apples_posts.push_back(m);
  checkCounts(obs.on("PEARS"), "PEARS");
  checkCounts(apples_posts, "APPLES");
  for (const CMOOSMsg& m : obs.on("PEARS")) BOOST_TEST_REQUIRE(m.GetSource() == "pXRelay_PEARS");

  const double iter_hz = std::stod(obs.latest("APPLES_ITER_HZ"));
  const double post_hz = std::stod(obs.latest("PEARS_POST_HZ"));
  BOOST_TEST(iter_hz > 15.0);
  BOOST_TEST(iter_hz < 30.0);
  BOOST_TEST(post_hz > 1.0);
  BOOST_TEST(post_hz <= iter_hz + 1.0);
}
