// uTermCommand as the guide's Alpha walk-through uses it (62.2.1): the console lists the
// cues, typing and TAB pick one, ENTER posts it to the MOOSDB, the up arrow posts it again.
#include <boost/test/unit_test.hpp>

#include "LiveMission.h"
#include "PtyProcess.h"

using namespace moos::test;

BOOST_AUTO_TEST_CASE(a_typed_cue_posts_its_value_to_the_moosdb) {
  MOOSDBProcess db;
  LiveMission mission(db, 1,
                      "ProcessConfig = uTermCommand\n{\n  AppTick = 10\n"
                      "  cmd = override_false --> MOOS_MANUAL_OVERRIDE --> false\n"
                      "  cmd = deploy_true --> DEPLOY --> true\n"
                      "  cmd = speed --> DESIRED_SPEED --> 1.5\n}\n");
  Observer obs(db.port(), "watch", {"DEPLOY", "MOOS_MANUAL_OVERRIDE", "DESIRED_SPEED"});
  PtyProcess term("uTermCommand", {mission.path});
  BOOST_REQUIRE_MESSAGE(term.waitForOutput("deploy_true     DEPLOY                \"true\"", 10),
                        term.output());
  term.mark();
  term.type("dep\t");
  BOOST_REQUIRE_MESSAGE(term.waitForOutput("<-- SELECT", 10), term.output());
  term.type("\r");
  BOOST_REQUIRE(obs.waitForValue("DEPLOY", "true", 10));
  BOOST_TEST(obs.on("DEPLOY").back().IsString());
  term.type("sp\t\r");
  BOOST_REQUIRE(obs.waitFor([&] { return !obs.on("DESIRED_SPEED").empty(); }, 10));
  BOOST_TEST(obs.on("DESIRED_SPEED").back().IsDouble());
  BOOST_TEST(obs.on("DESIRED_SPEED").back().GetDouble() == 1.5);
  // The up arrow twice brings back deploy_true; ENTER posts it again.
  term.type("\033[A\033[A\r");
  BOOST_TEST(obs.waitFor([&] { return obs.on("DEPLOY").size() >= 2; }, 10));
  BOOST_TEST(obs.on("MOOS_MANUAL_OVERRIDE").empty());
}
