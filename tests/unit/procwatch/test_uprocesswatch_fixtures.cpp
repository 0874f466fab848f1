#include <boost/test/unit_test.hpp>
#include <chrono>
#include <cstdlib>

#include "AppUnitTest.h"
#include "InProcessComms.h"
#include "UProcessWatch.h"

using moos::test::appcastText;
using moos::test::contains;
using moos::test::postedValues;

// The s4_delta mission as shipped: its uProcessWatch block and its Antler list.
BOOST_AUTO_TEST_CASE(delta_mission_block_is_accepted_and_watches_the_antler_list) {
  const char* shared = std::getenv("MOOSIVP_SHARED");
  BOOST_REQUIRE(shared);
  std::string error;
  auto mission =
      MissionFile::load(std::string(shared) + "/fixtures/missions/s4_delta/delta.moos", error);
  BOOST_REQUIRE_MESSAGE(mission, error);
  UProcessWatch app;
  InProcessComms comms("uProcessWatch", "henry");
  BOOST_REQUIRE(app.StartUp("uProcessWatch", *mission, comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, appcastText(app));
  comms.Connect();
  app.Step();
  BOOST_TEST(comms.Subscriptions().has("DB_CLIENTS"));
  BOOST_TEST(comms.Subscriptions().has("EXITED_NORMALLY"));
  BOOST_TEST(postedValues(comms, "PROC_WATCH_TIME_WARP") == std::vector<std::string>{"1"});
  BOOST_TEST(postedValues(comms, "PROC_WATCH_SUMMARY").empty());  // nothing known yet

  comms.Deliver("DB_CLIENTS",
                "uXMS_12,pLogger,uSimMarine,pNodeReporter,pMarinePID,pMarineViewer,pHelmIvP,"
                "uTimerScript,uProcessWatch,");
  app.Step();
  BOOST_TEST(postedValues(comms, "PROC_WATCH_SUMMARY") == std::vector<std::string>{"All Present"});
  BOOST_TEST(postedValues(comms, "PROC_WATCH_EVENT").size() == 7u);
  BOOST_TEST(postedValues(comms, "PROC_WATCH_FULL_SUMMARY").back() ==
             "pLogger(1/0),uSimMarine(1/0),pNodeReporter(1/0),pMarinePID(1/0),"
             "pMarineViewer(1/0),pHelmIvP(1/0),uTimerScript(1/0)");
  std::string text = appcastText(app);
  BOOST_TEST(contains(text, "Summary: All Present"), text);
  BOOST_TEST(contains(text,
                      "Antler List: pLogger,uSimMarine,pNodeReporter,pMarinePID,"
                      "pMarineViewer,pHelmIvP,uTimerScript"),
             text);
  BOOST_TEST(contains(text, "Noted to be present: [pHelmIvP]"), text);
  BOOST_TEST(!contains(text, "uXMS_12"), text);  // nowatch = uXMS*

  comms.Deliver("EXITED_NORMALLY", "uTimerScript", "uTimerScript");
  comms.Deliver("DB_CLIENTS", "pLogger,uSimMarine,pMarinePID,pMarineViewer,pHelmIvP,");
  app.Step();
  BOOST_TEST(postedValues(comms, "PROC_WATCH_SUMMARY").back() == "AWOL: pNodeReporter");
  BOOST_TEST(postedValues(comms, "PROC_WATCH_EVENT").back() ==
             "Process [uTimerScript] is gone but excused.");
  text = appcastText(app);
  BOOST_TEST(app.GetAppCast().getRunWarningCount() == 1u, text);
  BOOST_TEST(contains(text, "Process [ pNodeReporter ] is missing."), text);
  BOOST_TEST(contains(text, "EXCUSED"), text);
  BOOST_TEST(contains(text, "MISSING"), text);

  comms.Deliver("DB_CLIENTS",
                "pLogger,uSimMarine,pNodeReporter,pMarinePID,pMarineViewer,"
                "pHelmIvP,");
  app.Step();
  BOOST_TEST(postedValues(comms, "PROC_WATCH_SUMMARY").back() == "All Present");
  BOOST_TEST(postedValues(comms, "PROC_WATCH_EVENT").back() ==
             "Resurrected: [pNodeReporter]");
  BOOST_TEST(app.GetAppCast().getRunWarningCount() == 0u, appcastText(app));  // retracted
}
