// The mission file's lock-step globals, the protocol's LOCKSTEP_DONE values, and the
// process clock in lock-step (MOOSTime, the pacing clock, the stopwatch, random seeds).
#include <boost/test/unit_test.hpp>

#include "LockStepProtocol.h"
#include "LockStepSettings.h"
#include "MOOSRandomSeed.h"
#include "MOOSTime.h"

BOOST_AUTO_TEST_CASE(lock_step_is_off_unless_the_global_says_true) {
  BOOST_TEST(!LockStepSettings::fromMission(MissionFile::fromString("ServerPort = 9000\n")));
  BOOST_TEST(!LockStepSettings::fromMission(MissionFile::fromString("LockStep = false\n")));
  std::vector<std::string> problems;
  BOOST_TEST(!LockStepSettings::fromMission(MissionFile::fromString("LockStep = maybe\n", "m.moos"),
                                            &problems));
  BOOST_REQUIRE(problems.size() == 1u);
  BOOST_TEST(problems[0].find("m.moos: LockStep = maybe") == 0u);
}

BOOST_AUTO_TEST_CASE(defaults_and_every_setting) {
  auto d = LockStepSettings::fromMission(MissionFile::fromString("LockStep = TRUE\n"));
  BOOST_REQUIRE(d);
  BOOST_TEST(d->start == LockStepSettings::kDefaultStart);
  BOOST_TEST(d->seed == 0u);
  BOOST_TEST(d->wait_for.empty());
  BOOST_TEST(d->start_timeout == 10.0);

  auto s = LockStepSettings::fromMission(MissionFile::fromString(
      "LockStep = true\nLockStepStart = 1700000000.5\nLockStepSeed = 42\n"
      "LockStepWaitFor = uMayFinish, uXMS\nLockStepWaitFor = pShare\n"
      "LockStepStartTimeout = 3\nProcessConfig = a\n{\n  LockStepWaitFor = not_global\n}\n"));
  BOOST_REQUIRE(s);
  BOOST_TEST(s->start == 1700000000.5);
  BOOST_TEST(s->seed == 42u);
  BOOST_TEST(s->wait_for == (std::vector<std::string>{"uMayFinish", "uXMS", "pShare"}));
  BOOST_TEST(s->start_timeout == 3.0);
}

BOOST_AUTO_TEST_CASE(start_now_and_bad_values) {
  const double before = MOOSRealTime();
  auto now = LockStepSettings::fromMission(
      MissionFile::fromString("LockStep = true\nLockStepStart = now\n"));
  BOOST_REQUIRE(now);
  BOOST_TEST(now->start_is_now);
  BOOST_TEST(now->start >= before);
  std::vector<std::string> problems;
  auto bad = LockStepSettings::fromMission(
      MissionFile::fromString("LockStep = true\nLockStepStart = -5\nLockStepSeed = 2.5\n"
                              "LockStepStartTimeout = soon\n"),
      &problems);
  BOOST_REQUIRE(bad);
  BOOST_TEST(bad->start == LockStepSettings::kDefaultStart);
  BOOST_TEST(problems.size() == 3u);
}

BOOST_AUTO_TEST_CASE(done_values_round_trip) {
  lockstep::Done d;
  d.period = 0.125;
  BOOST_TEST(lockstep::encodeDone(d) == "period=0.125");
  d.leave = d.halt = true;
  const lockstep::Done back = lockstep::parseDone(lockstep::encodeDone(d));
  BOOST_TEST(back.period == 0.125);
  BOOST_TEST(back.leave);
  BOOST_TEST(back.halt);
  BOOST_TEST(!lockstep::parseDone("period=2").leave);
  BOOST_TEST(lockstep::isLockStepVar("LOCKSTEP_DONE"));
  BOOST_TEST(!lockstep::isLockStepVar("DEPLOY"));
}

BOOST_AUTO_TEST_CASE(the_process_clock_in_lock_step) {
  SetMOOSLockStep(true, 5000);
  BOOST_TEST(MOOSTime() == 5000.0);
  BOOST_TEST(MOOSLocalTime() == 5000.0);
  SetMOOSSkew(30);  // no skew in lock-step
  SetMOOSLockStepTime(5000.25);
  BOOST_TEST(MOOSTime() == 5000.25);
  BOOST_TEST(MOOSPacingTime() == 5000.25);
  BOOST_TEST(MOOSStopwatchTime() == 0.0);
  BOOST_TEST(MOOSRealTime() > 1e9);  // the wall clock stays the wall clock
  SetMOOSLockStep(false);
  SetMOOSSkew(0);
  BOOST_TEST(MOOSTime() > 1e9);
  BOOST_TEST(MOOSStopwatchTime() > 0.0);
}

BOOST_AUTO_TEST_CASE(fixed_seeds_repeat_and_differ_by_salt) {
  SetMOOSRandomSeedBase(7);
  const uint32_t a = MOOSRandomSeed("pMissionHash");
  BOOST_TEST(a == MOOSRandomSeed("pMissionHash"));
  BOOST_TEST(a != MOOSRandomSeed("uTimerScript"));
  SetMOOSRandomSeedBase(8);
  BOOST_TEST(a != MOOSRandomSeed("pMissionHash"));
  ClearMOOSRandomSeedBase();
}
