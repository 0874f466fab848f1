// uQueryDB against a real MOOSDB, as a mission script polls a running mission: it passes at
// once on what the DB holds, waits for a condition a poke makes true, gives up after
// max_time, fails on a fail condition, and polls a lock-step community whose clock stands.
#include <sys/wait.h>

#include <boost/test/unit_test.hpp>
#include <string>

#include "LiveMission.h"
#include "LockStepDriver.h"
#include "MOOSDBProcess.h"
#include "TestProcess.h"

using namespace moos::test;

namespace {

int exitCode(TestProcess& p, double timeout_s) {
  auto status = p.waitExit(timeout_s);
  BOOST_REQUIRE_MESSAGE(status.has_value(), "uQueryDB did not exit: " << p.output());
  BOOST_REQUIRE(WIFEXITED(*status));
  return WEXITSTATUS(*status);
}

void poke(const LiveMission& m, const std::string& pair) {
  TestProcess p("uPokeDB", {m.path, pair});
  BOOST_REQUIRE(p.waitExit(20).has_value());
}

}  // namespace

BOOST_AUTO_TEST_CASE(passes_at_once_on_what_the_db_holds_and_says_so_in_its_appcast) {
  MOOSDBProcess db;
  LiveMission m(db, 1, "");
  poke(m, "DEPLOY=true");
  Observer obs(db.port(), "observer", {"APPCAST"});
  TestProcess q("uQueryDB", {m.path, "--condition=DEPLOY = true", "--check_var=DB_TIME"});
  BOOST_TEST(exitCode(q, 20) == 0);
  BOOST_REQUIRE(obs.waitFor([&] { return !obs.on("APPCAST").empty(); }, 10));
  const std::string cast = obs.on("APPCAST").front().GetString();
  BOOST_TEST(cast.find("proc=uQueryDB") != std::string::npos, cast);
  BOOST_TEST(cast.find("Result: pass") != std::string::npos, cast);
  BOOST_TEST(cast.find("DEPLOY  true") != std::string::npos, cast);
}

BOOST_AUTO_TEST_CASE(waits_until_a_poke_makes_the_condition_hold) {
  MOOSDBProcess db;
  LiveMission m(db, 1, "ProcessConfig = uQueryDB\n{\n  condition = RETURN = true\n}\n");
  Observer obs(db.port(), "observer", {"DB_CLIENTS"});
  TestProcess q("uQueryDB", {m.path});
  // It is connected and waiting (it appears among the DB's clients and has not exited).
  BOOST_REQUIRE(obs.waitFor(
      [&] { return obs.latest("DB_CLIENTS").find("uQueryDB") != std::string::npos; }, 20));
  BOOST_TEST(!q.waitExit(0.2).has_value());
  poke(m, "RETURN=false");
  BOOST_TEST(!q.waitExit(0.5).has_value());
  poke(m, "RETURN=true");
  BOOST_TEST(exitCode(q, 20) == 0);
}

BOOST_AUTO_TEST_CASE(gives_up_after_max_time_and_fails_on_a_fail_condition) {
  MOOSDBProcess db;
  LiveMission m(db, 1, "");
  poke(m, "BHV_ERROR=stuck");
  TestProcess timed("uQueryDB", {m.path, "--condition=MISSION = complete", "--max_time=1"});
  BOOST_TEST(exitCode(timed, 20) == 1);
  TestProcess failed("uQueryDB",
                     {m.path, "--condition=MISSION = complete", "--fail=BHV_ERROR != \"\""});
  BOOST_TEST(exitCode(failed, 20) == 1);
  TestProcess bad("uQueryDB", {m.path, "--condition=(A = 1"});
  BOOST_TEST(exitCode(bad, 20) == 3);
  BOOST_TEST(bad.errorOutput().find("bad logic condition") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(polls_a_lock_step_community_while_its_clock_stands) {
  MOOSDBProcess db({}, "LockStep = true\nLockStepWaitFor = driver\n");
  LiveMission m(db, 1, "LockStep = true\n");
  LockStepDriver driver(db.port(), "driver", 1.0, {"DB_CLIENTS"});
  BOOST_REQUIRE(driver.nextTick(10));
  driver.post("STAGE", "two");
  driver.done();
  BOOST_REQUIRE(driver.nextTick(10));  // the driver holds the clock from here on
  TestProcess q("uQueryDB", {m.path, "--condition=STAGE = two"});
  BOOST_TEST(exitCode(q, 20) == 0);
  // A passive client leaves the community's records alone.
  for (int i = 0; i < 3; ++i) {
    driver.done();
    BOOST_REQUIRE(driver.nextTick(10));
  }
  for (const CMOOSMsg& c : driver.mailOn("DB_CLIENTS"))
    BOOST_TEST(c.GetString().find("uQueryDB") == std::string::npos);
}
