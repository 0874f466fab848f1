#include <boost/test/unit_test.hpp>

#include "AppUnitTest.h"
#include "InProcessComms.h"
#include "UMayFinish.h"

using moos::test::appcastText;

namespace {
std::string block(const std::string& body) {
  return "TERM_REPORTING = false\nProcessConfig = uMayFinish\n{\n" + body + "}\n";
}
}  // namespace

BOOST_AUTO_TEST_CASE(finishes_with_0_when_the_finish_variable_has_its_value) {
  UMayFinish app;
  InProcessComms comms("uMayFinish", "shoreside");
  BOOST_REQUIRE(app.StartUp("uMayFinish", MissionFile::fromString(block(""), "m.moos"), comms));
  BOOST_TEST(comms.Subscriptions().has("MISSION_EVALUATED"));
  BOOST_TEST(!comms.Subscriptions().has("DB_UPTIME"));  // no time limit
  comms.Connect();
  app.Step();
  BOOST_TEST(appcastText(app).find("DB_UPTIME: n/a") != std::string::npos);
  comms.Deliver("MISSION_EVALUATED", "false");
  app.Step();
  BOOST_TEST(!app.exitCode());
  comms.Deliver("MISSION_EVALUATED", "TRUE");
  app.Step();
  BOOST_REQUIRE(app.exitCode());
  BOOST_TEST(*app.exitCode() == UMayFinish::kFinished);
  const std::string text = appcastText(app);
  BOOST_TEST(text.find("Finish Var: MISSION_EVALUATED") != std::string::npos, text);
  BOOST_TEST(text.find("Max DBTime: -1") != std::string::npos, text);
  BOOST_TEST(text.find("MISSION_EVALUATED: TRUE") != std::string::npos, text);
}

BOOST_AUTO_TEST_CASE(times_out_with_1_after_max_db_uptime) {
  UMayFinish app;
  InProcessComms comms("uMayFinish", "shoreside");
  BOOST_REQUIRE(app.StartUp(
      "uMayFinish", MissionFile::fromString(block("max_db_uptime = 10\n"), "m.moos"), comms));
  BOOST_TEST(comms.Subscriptions().has("DB_UPTIME"));
  comms.Connect();
  comms.Deliver("DB_UPTIME", 10.0);
  app.Step();
  BOOST_TEST(!app.exitCode());
  comms.Deliver("DB_UPTIME", 10.5);
  app.Step();
  BOOST_REQUIRE(app.exitCode());
  BOOST_TEST(*app.exitCode() == UMayFinish::kTimedOut);
}

BOOST_AUTO_TEST_CASE(finish_wins_over_timeout_in_one_batch_and_numbers_compare_as_numbers) {
  UMayFinish app;
  InProcessComms comms("uMayFinish", "shoreside");
  BOOST_REQUIRE(
      app.StartUp("uMayFinish",
                  MissionFile::fromString(
                      block("finish_var = LAPS\nfinish_val = 3\nmax_db_uptime = 5\n"), "m.moos"),
                  comms));
  comms.Connect();
  comms.Deliver("DB_UPTIME", 6.0);
  comms.Deliver("LAPS", 3.0);
  app.Step();
  BOOST_REQUIRE(app.exitCode());
  BOOST_TEST(*app.exitCode() == UMayFinish::kFinished);
}

BOOST_AUTO_TEST_CASE(max_time_on_the_command_line_beats_the_block) {
  UMayFinish app;
  InProcessComms comms("uMayFinish", "shoreside");
  app.SetCommandLine(AppCommandLine::parse({"uMayFinish", "m.moos", "--max_time=3"}));
  BOOST_REQUIRE(app.StartUp(
      "uMayFinish", MissionFile::fromString(block("max_db_uptime = 3600\n"), "m.moos"), comms));
  BOOST_TEST(app.maxDBUptime() == 3.0);
  comms.Connect();
  comms.Deliver("DB_UPTIME", 4.0);
  app.Step();
  BOOST_REQUIRE(app.exitCode());
  BOOST_TEST(*app.exitCode() == UMayFinish::kTimedOut);
}

BOOST_AUTO_TEST_CASE(bad_input_is_a_warning_not_a_crash) {
  UMayFinish app;
  InProcessComms comms("uMayFinish", "shoreside");
  app.SetCommandLine(AppCommandLine::parse({"uMayFinish", "m.moos", "--max_time=soon"}));
  BOOST_REQUIRE(app.StartUp(
      "uMayFinish", MissionFile::fromString(block("finish_var =\nmax_db_uptime = x\n"), "m.moos"),
      comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() >= 2u);
  comms.Connect();
  comms.Deliver("DB_UPTIME", "late");
  app.Step();
  BOOST_TEST(!app.exitCode());
}
