// The uTimerScript app through InProcessComms: configuration, cue variables, posts and the quit
// handshake. Timing is the engine's test; here events are at time 0 or reached by forwarding, so no
// case waits on the clock.
#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <regex>

#include "AppUnitTest.h"
#include "InProcessComms.h"
#include "MissionFile.h"
#include "UTimerScript.h"

using moos::test::appcastText;

namespace {

std::string allWarnings(UTimerScript& app) {
  std::string text;
  for (const std::string& w : app.GetAppCast().getConfigWarnings()) text += w + "\n";
  return text;
}

std::string mission(const std::string& block) {
  return "TERM_REPORTING = false\nProcessConfig = uTimerScript\n{\n" + block + "}\n";
}

}  // namespace

// Listing 59: post, post, quit; the app exits once its EXITED_NORMALLY comes back.
BOOST_AUTO_TEST_CASE(simple_script_posts_then_quits_after_its_own_exit_post) {
  UTimerScript app;
  InProcessComms comms("uTimerScript", "alpha");
  BOOST_REQUIRE(app.StartUp("uTimerScript",
                            MissionFile::fromString(mission("  event = var=MOOS_MANUAL_OVERRIDE, "
                                                            "val=false\n  event = var=DEPLOY, "
                                                            "val=true\n  event = var=IX, val=3\n"
                                                            "  event = var=S, val=\"99\" // note\n"
                                                            "  event = var=L, val=\"a, b\"\n"
                                                            "  event = quit\n"),
                                                    "a.moos"),
                            comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, allWarnings(app));
  comms.SetEcho(true);
  comms.Connect();
  BOOST_TEST(app.Step());
  BOOST_TEST(comms.PostedTo("DEPLOY").at(0).GetString() == "true");
  BOOST_TEST(comms.PostedTo("MOOS_MANUAL_OVERRIDE").at(0).GetString() == "false");
  BOOST_TEST(comms.PostedTo("IX").at(0).IsDouble());
  BOOST_TEST(comms.PostedTo("S").at(0).GetString() == "99");    // quotes force a string
  BOOST_TEST(comms.PostedTo("L").at(0).GetString() == "a, b");  // and protect commas
  BOOST_REQUIRE(comms.PostedTo("EXITED_NORMALLY").size() == 1u);
  BOOST_TEST(comms.PostedTo("EXITED_NORMALLY")[0].GetString() == "uTimerScript");
  BOOST_TEST(!app.Step());  // its own post came back: quit
}

BOOST_AUTO_TEST_CASE(someone_elses_exited_normally_does_not_quit) {
  UTimerScript app;
  InProcessComms comms("uTimerScript", "alpha");
  BOOST_REQUIRE(app.StartUp(
      "uTimerScript", MissionFile::fromString(mission("  event = quit, time=1000\n"), "q.moos"),
      comms));
  comms.Connect();
  app.Step();
  comms.Deliver("EXITED_NORMALLY", "uTimerScript", "pOther");
  BOOST_TEST(app.Step());
}

BOOST_AUTO_TEST_CASE(renamed_cue_variables_pause_reset_and_forward) {
  UTimerScript app;
  InProcessComms comms("uTimerScript", "alpha");
  BOOST_REQUIRE(app.StartUp(
      "uTimerScript",
      MissionFile::fromString(mission("  paused = true\n  pause_var = MY_PAUSE\n"
                                      "  reset_var = MY_RESET\n  forward_var = MY_FWD\n"
                                      "  status_var = MY_STATUS\n  script_name = T1\n"
                                      "  event = var=A, val=\"n=$[COUNT] of $[TCOUNT]\", "
                                      "time=500\n"),
                              "c.moos"),
      comms));
  comms.Connect();
  app.Step();
  comms.Deliver("MY_FWD", 0.0);
  app.Step();
  BOOST_TEST(comms.PostedTo("A").empty());  // paused: forwarded but not posted
  comms.Deliver("MY_PAUSE", "Toggle");
  app.Step();
  BOOST_REQUIRE(comms.PostedTo("A").size() == 1u);
  BOOST_TEST(comms.PostedTo("A")[0].GetString() == "n=0 of 0");
  comms.Deliver("MY_RESET", "reset");
  comms.Deliver("MY_FWD", "0");
  app.Step();
  BOOST_REQUIRE(comms.PostedTo("A").size() == 2u);
  BOOST_TEST(comms.PostedTo("A")[1].GetString() == "n=0 of 1");
  BOOST_TEST(comms.PostedTo("UTS_STATUS").empty());
  BOOST_TEST(comms.PostedTo("MY_STATUS").back().GetString().find("name=T1, ") == 0u);
  BOOST_TEST(comms.PostedTo("MY_STATUS").back().GetString().find("resets=1/nolimit") !=
             std::string::npos);
  comms.Deliver("MY_PAUSE", "sometimes");
  app.Step();
  BOOST_TEST(appcastText(app).find("MY_PAUSE: expected true, false or toggle") !=
             std::string::npos);
}

BOOST_AUTO_TEST_CASE(bad_configuration_warns_with_the_expected_form) {
  UTimerScript app;
  InProcessComms comms("uTimerScript", "alpha");
  BOOST_REQUIRE(app.StartUp(
      "uTimerScript",
      MissionFile::fromString(mission("  event = var=A, val=1, time=-3\n  reset_time = soon\n"
                                      "  reset_max = -1\n  time_warp = 0\n  upon_awake = yes\n"
                                      "  randvar = varname=X, min=1\n  condition = (A = \n"
                                      "  delay_start = 5:2\n  time_zero = now\n"),
                              "b.moos"),
      comms));
  const std::string w = allWarnings(app);
  BOOST_TEST(w.find("time must be a number >= 0") != std::string::npos, w);
  BOOST_TEST(
      w.find("expected none, all-posted, end or a number of seconds > 0") != std::string::npos, w);
  BOOST_TEST(w.find("expected a whole number >= 0, nolimit, unlimited or any") != std::string::npos,
             w);
  BOOST_TEST(w.find("expected a warp > 0") != std::string::npos, w);
  BOOST_TEST(w.find("expected n/a, reset or restart") != std::string::npos, w);
  BOOST_TEST(w.find("needs min= and max=") != std::string::npos, w);
  BOOST_TEST(w.find("bad logic condition") != std::string::npos, w);
  BOOST_TEST(w.find("expected a delay >= 0") != std::string::npos, w);
  BOOST_TEST(w.find("expected script_start or db_start") != std::string::npos, w);
  BOOST_TEST(w.find("no event configured") != std::string::npos, w);
}
