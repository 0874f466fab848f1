// pEchoVar through InProcessComms: Listing 57.6's block (echoes and a FLIP:1 in upper case),
// the appcast of Listing 57.5, a cycle's warnings, and conditions.
#include <boost/test/unit_test.hpp>

#include "AppUnitTest.h"
#include "InProcessComms.h"
#include "MissionFile.h"
#include "PEchoVar.h"

using moos::test::contains;

namespace {

std::string mission(const std::string& block) {
  return moos::test::blockMission("pEchoVar", block);
}

const char* kListing6 =
    "  AppTick = 1\n  CommsTick = 1\n"
    "  echo = NAV_X      -> NAV_XX\n  echo = NAV_X      -> NAV_XPOS\n"
    "  echo = NAV_Y      -> NAV_YY\n  echo = NAV_Y      -> NAV_YPOS\n"
    "  //echo = NAV_YY    -> FOOBAR\n  //echo = FOOBAR    -> NAV_Y\n"
    "  echo = NAV_SPEED -> NAV_SPEED_ALT\n"
    "  FLIP:1  = source_variable  = NODE_REPORT_LOCAL\n  FLIP:1  = dest_variable    = FOOBAR\n"
    "  FLIP:1  = source_separator = ,\n  FLIP:1  = dest_separator   = #\n"
    "  FLIP:1  = filter = type == kayak\n  FLIP:1  = component = X -> xpos\n"
    "  FLIP:1      = component = Y -> ypos\n";

}  // namespace

BOOST_AUTO_TEST_CASE(listing_6_echoes_and_flips_with_the_listing_5_appcast) {
  PEchoVar app;
  InProcessComms comms("pEchoVar", "alpha");
  BOOST_REQUIRE(
      app.StartUp("pEchoVar", MissionFile::fromString(mission(kListing6), "a.moos"), comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, moos::test::appcastText(app));
  comms.Connect();
  for (const char* var : {"NAV_X", "NAV_Y", "NAV_SPEED", "NODE_REPORT_LOCAL"})
    BOOST_TEST(comms.Subscriptions().has(var), var);
  comms.Deliver("NAV_X", 12.5);
  comms.Deliver("NAV_SPEED", 2.0);
  comms.Deliver("NODE_REPORT_LOCAL", "NAME=alpha,X=12.5,Y=-3,TYPE=kayak");
  app.Step();
  BOOST_REQUIRE_EQUAL(comms.PostedTo("NAV_XX").size(), 1u);
  BOOST_TEST(comms.PostedTo("NAV_XX")[0].GetDouble() == 12.5);
  BOOST_TEST(comms.PostedTo("NAV_XPOS")[0].GetDouble() == 12.5);
  BOOST_TEST(comms.PostedTo("NAV_SPEED_ALT")[0].GetDouble() == 2.0);
  BOOST_TEST(comms.PostedTo("NAV_YY").empty());
  BOOST_TEST(comms.PostedTo("FOOBAR").at(0).GetString() == "xpos=12.5#ypos=-3");

  const std::string text = moos::test::appcastText(app);
  BOOST_TEST(contains(text, "conditions_met:  true\nhold_messages:  true\necho_latest_only: false"),
             text);
  BOOST_TEST(contains(text, "Echoes: (5)"), text);
  BOOST_TEST(contains(text, "NAV_X      -->  NAV_XX         1     1"), text);
  BOOST_TEST(contains(text, "NAV_Y      -->  NAV_YY         0     0"), text);
  BOOST_TEST(contains(text, "Flips: (1)"), text);
  BOOST_TEST(
      contains(text, "1    1     NODE_REPORT_LOCAL  FOOBAR  ,    #     type:kayak  X      xpos"),
      text);
  BOOST_TEST(
      contains(text, "1    1     NODE_REPORT_LOCAL  FOOBAR  ,    #     type:kayak  Y      ypos"),
      text);
}

BOOST_AUTO_TEST_CASE(a_cycle_is_a_config_and_run_warning_and_nothing_is_posted) {
  PEchoVar app;
  InProcessComms comms("pEchoVar", "alpha");
  BOOST_REQUIRE(app.StartUp("pEchoVar",
                            MissionFile::fromString(mission("  echo = NAV_Y -> NAV_YY\n"
                                                            "  echo = NAV_YY -> FOOBAR\n"
                                                            "  echo = FOOBAR -> NAV_Y\n"),
                                                    "c.moos"),
                            comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 1u);
  BOOST_TEST(app.GetAppCast().getRunWarningCount() == 1u);
  BOOST_TEST(
      contains(moos::test::appcastText(app), "echo cycle NAV_Y -> NAV_YY -> FOOBAR -> NAV_Y"),
      moos::test::appcastText(app));
  comms.Connect();
  BOOST_TEST(!comms.Subscriptions().has("NAV_Y"));
  comms.Deliver("NAV_Y", 1.0);
  app.Step();
  BOOST_TEST(comms.PostedTo("NAV_YY").empty());
}

BOOST_AUTO_TEST_CASE(condition_holds_mail_until_met_and_bad_lines_are_named) {
  PEchoVar app;
  InProcessComms comms("pEchoVar", "alpha");
  BOOST_REQUIRE(app.StartUp("pEchoVar",
                            MissionFile::fromString(mission("  echo = FOO -> BAR\n"
                                                            "  condition = DEGREES <= 32\n"
                                                            "  echo = FOO BAR\n"
                                                            "  flip:1 = colour = red\n"
                                                            "  hold_messages = maybe\n"),
                                                    "h.moos"),
                            comms));
  const std::string warnings = moos::test::appcastText(app);
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 4u, warnings);
  BOOST_TEST(contains(warnings, "h.moos:7: bad value for 'echo'"), warnings);
  BOOST_TEST(contains(warnings, "unknown flip component 'colour'"), warnings);
  comms.Connect();
  BOOST_TEST(comms.Subscriptions().has("DEGREES"));
  comms.Deliver("FOO", "apples");
  comms.Deliver("FOO", "pears");
  app.Step();
  BOOST_TEST(contains(moos::test::appcastText(app), "conditions_met:  false"),
             moos::test::appcastText(app));
  comms.Deliver("FOO", "grapes");
  comms.Deliver("DEGREES", 30.0);
  app.Step();
  BOOST_REQUIRE_EQUAL(comms.PostedTo("BAR").size(), 1u);
  BOOST_TEST(comms.PostedTo("BAR")[0].GetString() == "grapes");
}

// missions/s1_alpha_deadman's block: a flip with a named key and default separators, and an
// echo, both under a condition.
BOOST_AUTO_TEST_CASE(named_flip_key_and_condition_of_the_deadman_mission) {
  PEchoVar app;
  InProcessComms comms("pEchoVar", "alpha");
  BOOST_REQUIRE(app.StartUp(
      "pEchoVar",
      MissionFile::fromString(mission("  echo      = HEARTBEAT_RAW -> CONTINUE_MISSION\n"
                                      "  condition = RETURN = false\n"
                                      "  flip:pos = source_variable = NODE_REPORT_LOCAL\n"
                                      "  flip:pos = dest_variable   = VEHICLE_POS\n"
                                      "  flip:pos = filter          = type == kayak\n"
                                      "  flip:pos = component       = X -> x\n"
                                      "  flip:pos = component       = Y -> y\n"),
                              "m.moos"),
      comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, moos::test::appcastText(app));
  comms.Connect();
  comms.Deliver("RETURN", "false");
  comms.Deliver("NODE_REPORT_LOCAL", "NAME=a,X=0,Y=-2.5,SPD=0,HDG=180,TYPE=kayak,COLOR=yellow");
  comms.Deliver("HEARTBEAT_RAW", 3.0);
  app.Step();
  BOOST_TEST(comms.PostedTo("CONTINUE_MISSION").size() == 1u);
  BOOST_REQUIRE_EQUAL(comms.PostedTo("VEHICLE_POS").size(), 1u);
  BOOST_TEST(comms.PostedTo("VEHICLE_POS")[0].GetString() == "x=0,y=-2.5");
  comms.Deliver("RETURN", "true");
  comms.Deliver("HEARTBEAT_RAW", 4.0);
  app.Step();
  BOOST_TEST(comms.PostedTo("CONTINUE_MISSION").size() == 1u);  // returning: held
}
