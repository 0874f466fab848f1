#include <boost/test/unit_test.hpp>
#include <chrono>
#include <cstdlib>

#include "AppUnitTest.h"
#include "InProcessComms.h"
#include "UProcessWatch.h"

using moos::test::appcastText;
using moos::test::contains;
using moos::test::postedValues;

BOOST_AUTO_TEST_CASE(listing_71_presence_variables_mapping_and_heartbeat) {
  const char* mission =
      "TERM_REPORTING = false\nMOOSTimeWarp = 1\nProcessConfig = uProcessWatch\n{\n"
      "  AppTick = 4\n  CommsTick = 4\n  watch_all = true    // The default is true.\n"
      "  watch    = pMarinePID:PID_OK\n  watch    = uSimMarine:USM_OK\n  nowatch = uXMS*\n"
      "  allow_retractions = true\n  summary_wait = 10 // Seconds. Default is -1.\n"
      "  post_mapping = PROC_WATCH_FULL_SUMMARY, UPW_FULL_SUMMARY\n}\n";
  UProcessWatch app;
  InProcessComms comms("uProcessWatch");
  BOOST_REQUIRE(app.StartUp("uProcessWatch", MissionFile::fromString(mission, "l.moos"), comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, appcastText(app));
  comms.Connect();
  comms.Deliver("DB_CLIENTS", "pMarinePID,");
  app.Step();
  BOOST_TEST(postedValues(comms, "PROC_WATCH_SUMMARY").back() == "AWOL: uSimMarine");
  BOOST_TEST(postedValues(comms, "PID_OK") == std::vector<std::string>{"true"});
  BOOST_TEST(postedValues(comms, "USM_OK") == std::vector<std::string>{"false"});
  BOOST_TEST(postedValues(comms, "PROC_WATCH_FULL_SUMMARY").empty());  // mapped
  BOOST_TEST(postedValues(comms, "UPW_FULL_SUMMARY").back() == "pMarinePID(1/0),uSimMarine(0/0)");

  comms.Deliver("DB_CLIENTS", "pMarinePID,uSimMarine,");
  app.Step();
  BOOST_TEST(postedValues(comms, "USM_OK").back() == "true");
  BOOST_TEST(postedValues(comms, "PID_OK").size() == 1u);  // posted on change only
  comms.Deliver("PMARINEPID_STATUS", "AppErrorFlag=false,Uptime=3,cpuload=0.34,MOOSName=pMarinePID",
                "pMarinePID");
  comms.Deliver("PMARINEPID_STATUS", "AppErrorFlag=false,Uptime=5,cpuload=0.25,MOOSName=pMarinePID",
                "pMarinePID");
  app.Step();
  const std::string text = appcastText(app);
  BOOST_TEST(contains(text, "pMarinePID          WATCH DB      OK       0.25      0.34"), text);
  const size_t summaries = postedValues(comms, "PROC_WATCH_SUMMARY").size();
  comms.Deliver("DB_CLIENTS", "pMarinePID,uSimMarine,");
  app.Step();
  BOOST_TEST(postedValues(comms, "PROC_WATCH_SUMMARY").size() == summaries);  // unchanged, not due
}

BOOST_AUTO_TEST_CASE(heartbeat_reposts_the_unchanged_summary) {
  const char* mission =
      "TERM_REPORTING = false\nMOOSTimeWarp = 100\nProcessConfig = uProcessWatch\n{\n"
      "  AppTick = 50\n  summary_wait = 2\n}\n";
  UProcessWatch app;
  InProcessComms comms("uProcessWatch");
  BOOST_REQUIRE(app.StartUp("uProcessWatch", MissionFile::fromString(mission, "h.moos"), comms));
  comms.Connect();
  comms.Deliver("DB_CLIENTS", "pA,");
  app.Step();
  BOOST_REQUIRE(postedValues(comms, "PROC_WATCH_SUMMARY").size() == 1u);
  // 2 s of MOOS time at warp 100 is 20 ms of real time; give it up to 2 s.
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (std::chrono::steady_clock::now() < end &&
         postedValues(comms, "PROC_WATCH_SUMMARY").size() < 2)
    app.Step();
  BOOST_TEST(postedValues(comms, "PROC_WATCH_SUMMARY").size() >= 2u);
  BOOST_TEST(postedValues(comms, "PROC_WATCH_SUMMARY").back() == "All Present");
}

BOOST_AUTO_TEST_CASE(retractions_off_keeps_the_warning_and_bad_config_is_named) {
  const char* mission =
      "TERM_REPORTING = false\nProcessConfig = uProcessWatch\n{\n  allow_retractions = false\n"
      "  watch_all = sometimes\n  watch = uXMS*:X_OK\n  nowatch = pA:B\n"
      "  post_mapping = PROC_WATCH_EVENT\n}\n";
  UProcessWatch app;
  InProcessComms comms("uProcessWatch");
  BOOST_REQUIRE(app.StartUp("uProcessWatch", MissionFile::fromString(mission, "r.moos"), comms));
  const std::string text = appcastText(app);
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 4u, text);
  BOOST_TEST(contains(text, "expected true, false, antler or dbclients"), text);
  BOOST_TEST(contains(text, "expected post_mapping = VAR, NEWVAR"), text);
  comms.Connect();
  comms.Deliver("DB_CLIENTS", "pA,pB,");
  app.Step();
  comms.Deliver("DB_CLIENTS", "pA,");
  app.Step();
  BOOST_TEST(app.GetAppCast().getRunWarningCount() == 1u);
  comms.Deliver("DB_CLIENTS", "pA,pB,");
  app.Step();
  BOOST_TEST(postedValues(comms, "PROC_WATCH_SUMMARY").back() == "All Present");
  BOOST_TEST(app.GetAppCast().getRunWarningCount() == 1u);  // not retracted
  comms.Deliver("EXITED_NORMALLY", "pB", "pA");
  app.Step();
  BOOST_TEST(contains(appcastText(app), "EXITED_NORMALLY=pB from pA ignored"), appcastText(app));
}
