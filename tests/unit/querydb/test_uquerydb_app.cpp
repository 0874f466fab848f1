// uQueryDB's app through InProcessComms: conditions from its block and its command line,
// subscriptions, the exit codes, the one appcast.
#include <boost/test/unit_test.hpp>

#include "AppUnitTest.h"
#include "InProcessComms.h"
#include "UQueryDB.h"

using moos::test::appcastText;
using moos::test::blockMission;
using moos::test::contains;

namespace {
// The app started on `block` with extra command-line arguments, connected.
struct Run {
  UQueryDB app;
  InProcessComms comms{"uQueryDB", "alpha"};
  Run(const std::string& block, const std::vector<std::string>& args = {}) {
    std::vector<std::string> all{"uQueryDB", "m.moos"};
    all.insert(all.end(), args.begin(), args.end());
    app.SetCommandLine(AppCommandLine::parse(all));
    ok = app.StartUp("uQueryDB", MissionFile::fromString(blockMission("uQueryDB", block), "m.moos"),
                     comms);
    comms.Connect();
  }
  bool ok = false;
};
}  // namespace

BOOST_AUTO_TEST_CASE(passes_with_0_once_every_pass_condition_holds) {
  Run r("pass_condition = DEPLOY = true\n", {"--condition=IVPHELM_STATE = DRIVE"});
  BOOST_REQUIRE(r.ok);
  r.app.Step();  // registers, then the snapshot
  BOOST_TEST(r.comms.Subscriptions().has("DEPLOY"));
  BOOST_TEST(r.comms.Subscriptions().has("IVPHELM_STATE"));
  r.comms.Deliver("DEPLOY", "true");
  r.app.Step();
  BOOST_TEST(!r.app.exitCode());
  r.comms.Deliver("IVPHELM_STATE", "DRIVE");
  r.app.Step();
  BOOST_REQUIRE(r.app.exitCode());
  BOOST_TEST(*r.app.exitCode() == UQueryDB::kPass);
  const std::string text = appcastText(r.app);
  BOOST_TEST(contains(text, "Result: pass"), text);
  BOOST_TEST(contains(text, "  pass_conditions: 2"), text);
  BOOST_TEST(contains(text, "  Exit Value:    0"), text);
}

BOOST_AUTO_TEST_CASE(a_fail_condition_fails_with_1_and_max_time_gives_up_with_1) {
  Run failing("", {"--condition=DEPLOY = true", "--fail=BHV_ERROR = crash"});
  BOOST_REQUIRE(failing.ok);
  failing.app.Step();
  failing.comms.Deliver("BHV_ERROR", "crash");
  failing.app.Step();
  BOOST_REQUIRE(failing.app.exitCode());
  BOOST_TEST(*failing.app.exitCode() == UQueryDB::kFail);

  Run shown("", {"--check_var=NAV_X"});
  BOOST_REQUIRE(shown.ok);
  shown.app.Step();
  BOOST_TEST(shown.comms.Subscriptions().has("NAV_X"));
  shown.comms.Deliver("NAV_X", 4.0);
  shown.app.Step();  // no condition: passes at once
  BOOST_REQUIRE(shown.app.exitCode());
  BOOST_TEST(*shown.app.exitCode() == UQueryDB::kPass);
  BOOST_TEST(contains(appcastText(shown.app), "NAV_X  4"));
}

BOOST_AUTO_TEST_CASE(max_time_gives_up_with_1) {
  SetMOOSLockStep(true, 1000);  // a clock the test moves
  {
    Run waiting("max_time = 30\n", {"--condition=DEPLOY = true"});
    BOOST_REQUIRE(waiting.ok);
    waiting.app.Step();
    SetMOOSLockStepTime(1029);
    waiting.app.Step();
    BOOST_TEST(!waiting.app.exitCode());
    SetMOOSLockStepTime(1031);
    waiting.app.Step();
    BOOST_REQUIRE(waiting.app.exitCode());
    BOOST_TEST(*waiting.app.exitCode() == UQueryDB::kFail);
    const std::string text = appcastText(waiting.app);
    BOOST_TEST(contains(text, "  Elapsed Time:  31.00"), text);
    BOOST_TEST(contains(text, "Result: fail: DEPLOY = true"), text);
  }
  SetMOOSLockStep(false);
}

BOOST_AUTO_TEST_CASE(a_bad_condition_does_not_run) {
  Run bad("", {"--condition=DEPLOY = = true"});
  BOOST_TEST(!bad.ok);
  BOOST_REQUIRE(bad.app.exitCode());
  BOOST_TEST(*bad.app.exitCode() == UQueryDB::kCouldNotRun);
}
