#include <boost/test/unit_test.hpp>
#include <chrono>
#include <cstdlib>

#include "InProcessComms.h"
#include "UProcessWatch.h"

namespace {
std::string report(UProcessWatch& app) {
  auto cast = app.MakeAppCast();
  return cast ? cast->getFormattedString() : "";
}

std::vector<std::string> values(const InProcessComms& comms, const std::string& var) {
  std::vector<std::string> out;
  for (const CMOOSMsg& m : comms.PostedTo(var)) out.push_back(m.GetAsString());
  return out;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}
}  // namespace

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
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, report(app));
  comms.Connect();
  app.Step();
  BOOST_TEST(comms.Subscriptions().has("DB_CLIENTS"));
  BOOST_TEST(comms.Subscriptions().has("EXITED_NORMALLY"));
  BOOST_TEST(values(comms, "PROC_WATCH_TIME_WARP") == std::vector<std::string>{"1"});
  BOOST_TEST(values(comms, "PROC_WATCH_SUMMARY").empty());  // nothing known yet

  comms.Deliver("DB_CLIENTS",
                "uXMS_12,pLogger,uSimMarine,pNodeReporter,pMarinePID,pMarineViewer,pHelmIvP,"
                "uTimerScript,uProcessWatch,");
  app.Step();
  BOOST_TEST(values(comms, "PROC_WATCH_SUMMARY") == std::vector<std::string>{"All Present"});
  BOOST_TEST(values(comms, "PROC_WATCH_EVENT").size() == 7u);
  BOOST_TEST(values(comms, "PROC_WATCH_FULL_SUMMARY").back() ==
             "pLogger(1/0),uSimMarine(1/0),pNodeReporter(1/0),pMarinePID(1/0),"
             "pMarineViewer(1/0),pHelmIvP(1/0),uTimerScript(1/0)");
  std::string text = report(app);
  BOOST_TEST(has(text, "Summary: All Present"), text);
  BOOST_TEST(has(text,
                 "Antler List: pLogger,uSimMarine,pNodeReporter,pMarinePID,"
                 "pMarineViewer,pHelmIvP,uTimerScript"),
             text);
  BOOST_TEST(has(text, "Noted to be present: [pHelmIvP]"), text);
  BOOST_TEST(!has(text, "uXMS_12"), text);  // nowatch = uXMS*

  comms.Deliver("EXITED_NORMALLY", "uTimerScript", "uTimerScript");
  comms.Deliver("DB_CLIENTS", "pLogger,uSimMarine,pMarinePID,pMarineViewer,pHelmIvP,");
  app.Step();
  BOOST_TEST(values(comms, "PROC_WATCH_SUMMARY").back() == "AWOL: pNodeReporter");
  BOOST_TEST(values(comms, "PROC_WATCH_EVENT").back() ==
             "Process [uTimerScript] is gone but excused.");
  text = report(app);
  BOOST_TEST(app.GetAppCast().getRunWarningCount() == 1u, text);
  BOOST_TEST(has(text, "Process [ pNodeReporter ] is missing."), text);
  BOOST_TEST(has(text, "EXCUSED"), text);
  BOOST_TEST(has(text, "MISSING"), text);

  comms.Deliver("DB_CLIENTS",
                "pLogger,uSimMarine,pNodeReporter,pMarinePID,pMarineViewer,"
                "pHelmIvP,");
  app.Step();
  BOOST_TEST(values(comms, "PROC_WATCH_SUMMARY").back() == "All Present");
  BOOST_TEST(values(comms, "PROC_WATCH_EVENT").back() ==
             "Process [pNodeReporter] is resurrected!!!");
  BOOST_TEST(app.GetAppCast().getRunWarningCount() == 0u, report(app));  // retracted
}
