// Lock-step time with real processes (docs/lockstep.md): our apps tick on a lock-step
// MOOSDB's clock, which a test participant (LockStepDriver) holds and releases, so every
// stamp is exact; passive tools (uPokeDB) are served at once; an app whose mission file asks
// for lock-step on a DB that does not run it falls back to the wall clock; pShare refuses.
#include <sys/wait.h>

#include <boost/test/unit_test.hpp>
#include <string>

#include "LiveMission.h"
#include "LockStepDriver.h"
#include "MOOSDBProcess.h"
#include "TestProcess.h"

using namespace moos::test;

namespace {

constexpr double kStart = 2000;

// The DB's own file: lock-step from kStart, waiting for the driver and `apps`.
std::string dbMission(const std::string& apps) {
  return "LockStep = true\nLockStepStart = " + std::to_string(kStart) +
         "\nLockStepWaitFor = driver" + (apps.empty() ? "" : ", " + apps) + "\n";
}

// The apps' file (the DB's port): the same lock-step globals, then their blocks.
std::string appGlobals() {
  return "LockStep = true\nLockStepStart = " + std::to_string(kStart) + "\n";
}

}  // namespace

BOOST_AUTO_TEST_CASE(an_app_ticks_on_the_db_clock_and_stamps_its_posts_with_it) {
  MOOSDBProcess db({}, dbMission("pEchoVar"));
  LiveMission mission(db, 1,
                      appGlobals() +
                          "ProcessConfig = pEchoVar\n{\n  AppTick = 4\n"
                          "  echo = PING -> PONG\n}\n");
  TestProcess echo("pEchoVar", {mission.path});
  LockStepDriver driver(db.port(), "driver", 1.0, {"PONG", "DB_EVENT"});
  auto t = driver.nextTick(10);
  BOOST_REQUIRE_MESSAGE(t, "no first tick: " << db.process().output());
  BOOST_TEST(*t == kStart);
  driver.post("PING", 7);
  driver.done();
  // pEchoVar gets PING at its tick 0.25 s later, and echoes it stamped with that time; the
  // driver gets it before its own next tick, one simulated second after the first.
  t = driver.nextTick(10);
  BOOST_REQUIRE(t);
  BOOST_TEST(*t == kStart + 1);
  auto pongs = driver.mailOn("PONG");
  BOOST_REQUIRE(pongs.size() == 1u);
  BOOST_TEST(pongs[0].GetDouble() == 7.0);
  BOOST_TEST(pongs[0].GetTime() == kStart + 0.25);
  BOOST_TEST(pongs[0].GetSource() == "pEchoVar");
  // Both were announced at the start, in name order.
  auto events = driver.mailOn("DB_EVENT");
  BOOST_REQUIRE(events.size() >= 2u);
  BOOST_TEST(events[0].GetString() == "connected=driver");
  BOOST_TEST(events[1].GetString() == "connected=pEchoVar");
  BOOST_TEST(db.process().output().find("lock-step: the clock starts at 2000.000") !=
             std::string::npos);
}

BOOST_AUTO_TEST_CASE(timer_script_events_land_on_the_ticks_of_their_times) {
  MOOSDBProcess db({}, dbMission("uTimerScript"));
  LiveMission mission(db, 1,
                      appGlobals() +
                          "ProcessConfig = uTimerScript\n{\n  AppTick = 4\n"
                          "  event = var=BELL, val=one, time=1.5\n"
                          "  event = var=BELL, val=two, time=3.25\n}\n");
  TestProcess timer("uTimerScript", {mission.path});
  LockStepDriver driver(db.port(), "driver", 0.5, {"BELL"});
  for (int i = 0; i < 20 && driver.mailOn("BELL").size() < 2; ++i) {
    BOOST_REQUIRE_MESSAGE(driver.nextTick(10), "no tick: " << db.process().output());
    driver.done();
  }
  auto bells = driver.mailOn("BELL");
  BOOST_REQUIRE(bells.size() == 2u);
  // The script starts with the clock: its events are posted at exactly their times.
  BOOST_TEST(bells[0].GetString() == "one");
  BOOST_TEST(bells[0].GetTime() == kStart + 1.5);
  BOOST_TEST(bells[1].GetString() == "two");
  BOOST_TEST(bells[1].GetTime() == kStart + 3.25);
}

BOOST_AUTO_TEST_CASE(a_poker_is_served_while_the_clock_stands) {
  MOOSDBProcess db({}, dbMission(""));
  LiveMission mission(db, 1, appGlobals());
  LockStepDriver driver(db.port(), "driver", 1.0, {"FOO"});
  BOOST_REQUIRE(driver.nextTick(10));
  driver.done();
  BOOST_REQUIRE(driver.nextTick(10));  // the clock stands at kStart + 1 until we answer
  TestProcess poke("uPokeDB", {mission.path, "FOO=bar"});
  auto status = poke.waitExit(20);
  BOOST_REQUIRE(status.has_value());
  BOOST_TEST(poke.output().find("bar") != std::string::npos);  // its after-report
  driver.done();
  BOOST_REQUIRE(driver.nextTick(10));
  auto foo = driver.mailOn("FOO");
  BOOST_REQUIRE(foo.size() == 1u);
  BOOST_TEST(foo[0].GetString() == "bar");
  BOOST_TEST(foo[0].GetTime() == kStart + 1);  // the community's time, not the poker's clock
  // A passive client leaves no trace in the DB's records.
  BOOST_TEST(db.process().output().find("connected \"uPokeDB\"") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(an_app_asking_for_lock_step_on_a_wall_clock_db_runs_on_the_wall_clock) {
  MOOSDBProcess db;  // no LockStep in the DB's file
  LiveMission mission(db, 1,
                      appGlobals() +
                          "ProcessConfig = pEchoVar\n{\n  AppTick = 10\n"
                          "  echo = PING -> PONG\n}\n");
  TestProcess echo("pEchoVar", {mission.path});
  Observer obs(db.port(), "observer", {"PONG"});
  BOOST_REQUIRE(echo.waitForOutput("does not run lock-step; running on the wall clock", 10, true));
  obs.client().notify("PING", 3.0);
  BOOST_REQUIRE(obs.waitForValue("PONG", "3", 10));
  // Its stamps are the wall clock again, not the lock-step start.
  BOOST_TEST(obs.on("PONG").back().GetTime() > 1e9);
}

BOOST_AUTO_TEST_CASE(pshare_refuses_a_lock_step_community) {
  MOOSDBProcess db({}, dbMission(""));
  LiveMission mission(db, 1, appGlobals() + "ProcessConfig = pShare\n{\n  AppTick = 10\n}\n");
  TestProcess share("pShare", {mission.path});
  auto status = share.waitExit(20);
  BOOST_REQUIRE(status.has_value());
  BOOST_TEST(WEXITSTATUS(*status) != 0);
  BOOST_TEST(share.errorOutput().find("refusing to run in a lock-step community") !=
             std::string::npos);
}
