#include <unistd.h>

#include <boost/test/unit_test.hpp>

#include "AppCastingMOOSApp.h"
#include "InProcessComms.h"
#include "MBUtils.h"

namespace {

class CastApp : public AppCastingMOOSApp {
 public:
  CastApp() { Params().add("threshold", threshold, "values above it are bad"); }
  double threshold = 10;
  int good = 0;

 protected:
  bool OnStartUp() override { return AppCastingMOOSApp::OnStartUp(); }
  bool OnNewMail(MOOSMSG_LIST& mail) override {
    AppCastingMOOSApp::OnNewMail(mail);
    for (const CMOOSMsg& m : mail) {
      if (m.GetKey() == "APPCAST_REQ") throw std::runtime_error("APPCAST_REQ not removed");
      if (m.GetDouble() > threshold)
        reportRunWarning("Bad value: " + doubleToStringX(m.GetDouble()));
      else
        ++good;
    }
    return true;
  }
  bool Iterate() override {
    AppCastingMOOSApp::Iterate();
    AppCastingMOOSApp::PostReport();
    return true;
  }
  bool buildReport() override {
    m_msgs << "Good values: " << good << "\n";
    return true;
  }
};

const char* kMission = R"(Community = alpha
TERM_REPORTING = false
ProcessConfig = pCast
{
  AppTick = 4
  term_report_interval = 0
  threshold = 5
  max_appcast_events = 3
  unknown_thing = 2
}
)";

std::vector<AppCast> casts(const InProcessComms& comms) {
  std::vector<AppCast> out;
  for (const CMOOSMsg& m : comms.PostedTo("APPCAST"))
    if (auto ac = AppCast::fromString(m.GetString())) out.push_back(*ac);
  return out;
}

void runStartupCasts(CastApp& app, InProcessComms& comms) {
  for (int i = 0; i < 5; ++i) app.Step();
  comms.ClearPosted();
}

}  // namespace

BOOST_AUTO_TEST_CASE(appcast_published_only_on_request) {
  CastApp app;
  InProcessComms comms("pCast", "alpha");
  BOOST_REQUIRE(app.StartUp("pCast", MissionFile::fromString(kMission, "c.moos"), comms));
  BOOST_CHECK(!app.GetTermReporting());
  comms.Connect();
  app.Step();
  BOOST_CHECK(comms.Subscriptions().has("APPCAST_REQ"));
  // The first appcast goes out unasked, so viewers discover the app; only that one, as
  // the original's logs show.
  BOOST_REQUIRE_EQUAL(casts(comms).size(), 1u);
  BOOST_CHECK_EQUAL(casts(comms)[0].getIteration(), 1u);
  comms.ClearPosted();
  for (int i = 0; i < 6; ++i) app.Step();
  BOOST_CHECK(casts(comms).empty());

  comms.Deliver("APPCAST_REQ",
                std::string("node=alpha,app=pCast,duration=3.0,key=uMAC_1:app,thresh=any"));
  comms.Deliver("X", 1.0);
  app.Step();
  auto got = casts(comms);
  BOOST_REQUIRE_EQUAL(got.size(), 1u);
  BOOST_CHECK_EQUAL(got[0].getProcName(), "pCast");
  BOOST_CHECK_EQUAL(got[0].getNodeName(), "alpha");
  BOOST_CHECK_EQUAL(got[0].getIteration(), 8u);
  BOOST_CHECK_EQUAL(got[0].getMessages(), "Good values: 1\n");
  BOOST_REQUIRE_EQUAL(got[0].getConfigWarnings().size(), 1u);
  BOOST_CHECK_EQUAL(got[0].getConfigWarnings()[0], "c.moos:9: unknown parameter 'unknown_thing'");
  BOOST_CHECK_EQUAL(app.threshold, 5);

  // A request for another node or app is ignored.
  comms.ClearPosted();
  CastApp other;
  InProcessComms comms2("pCast", "alpha");
  BOOST_REQUIRE(other.StartUp("pCast", MissionFile::fromString(kMission, "c.moos"), comms2));
  comms2.Connect();
  runStartupCasts(other, comms2);
  comms2.Deliver("APPCAST_REQ", std::string("node=bravo,app=pCast,duration=3,key=k,thresh=any"));
  other.Step();
  BOOST_CHECK(casts(comms2).empty());
}

BOOST_AUTO_TEST_CASE(run_warning_threshold) {
  CastApp app;
  InProcessComms comms("pCast", "alpha");
  BOOST_REQUIRE(app.StartUp("pCast", MissionFile::fromString(kMission, "c.moos"), comms));
  comms.Connect();
  runStartupCasts(app, comms);
  comms.Deliver("APPCAST_REQ", std::string("node=all,app=all,duration=3,key=k,thresh=run_warning"));
  app.Step();
  BOOST_CHECK(casts(comms).empty());
  comms.Deliver("X", 50.0);
  app.Step();
  auto got = casts(comms);
  BOOST_REQUIRE_EQUAL(got.size(), 1u);
  BOOST_CHECK_EQUAL(got[0].getRunWarningCount(), 1u);
  BOOST_CHECK_EQUAL(got[0].getRunWarnings()[0].text, "Bad value: 50");
  app.Step();
  BOOST_CHECK_EQUAL(casts(comms).size(), 1u);  // nothing new, nothing sent
}

BOOST_AUTO_TEST_CASE(iteration_variables_and_pid) {
  CastApp app;
  InProcessComms comms("pCast", "alpha");
  BOOST_REQUIRE(app.StartUp("pCast", MissionFile::fromString(kMission, "c.moos"), comms));
  comms.Connect();
  app.Step();
  app.Step();
  BOOST_CHECK_EQUAL(comms.PostedTo("PCAST_ITER_GAP").size(), 1u);  // not on the first one
  BOOST_CHECK_EQUAL(comms.PostedTo("PCAST_ITER_LEN").size(), 2u);
  BOOST_CHECK_GE(comms.PostedTo("PCAST_ITER_LEN")[0].GetDouble(), 0);
  // Like the original's framework, no <APP>_PID unless the app asks for it.
  BOOST_CHECK(comms.PostedTo("PCAST_PID").empty());

  CastApp with_pid;
  with_pid.PostPidOnConnect();
  InProcessComms comms2("pCast", "alpha");
  BOOST_REQUIRE(with_pid.StartUp("pCast", MissionFile::fromString(kMission, "c.moos"), comms2));
  comms2.Connect();
  with_pid.Step();
  with_pid.Step();
  BOOST_REQUIRE_EQUAL(comms2.PostedTo("PCAST_PID").size(), 1u);
  BOOST_CHECK_EQUAL(comms2.PostedTo("PCAST_PID")[0].GetDouble(), double(getpid()));
}

BOOST_AUTO_TEST_CASE(events_and_unhandled_lines) {
  CastApp app;
  InProcessComms comms("pCast", "alpha");
  BOOST_REQUIRE(app.StartUp("pCast", MissionFile::fromString(kMission, "c.moos"), comms));
  for (int i = 0; i < 5; ++i) app.reportEvent("event " + std::to_string(i));
  app.reportUnhandledConfigWarning("AppTick=10");  // the framework's: no warning
  app.reportUnhandledConfigWarning("foobar=abracadabra");
  app.reportRunWarning("w");
  app.retractRunWarning("w");
  auto ac = app.MakeAppCast();
  BOOST_REQUIRE(ac);
  BOOST_CHECK_EQUAL(ac->getEvents().size(), 3u);  // max_appcast_events = 3
  BOOST_CHECK_EQUAL(ac->getEvents()[0].text, "event 4");
  BOOST_REQUIRE_EQUAL(ac->getConfigWarnings().size(), 2u);
  BOOST_CHECK_EQUAL(ac->getConfigWarnings()[1], "Unhandled config line: foobar=abracadabra");
  BOOST_CHECK_EQUAL(ac->getRunWarningCount(), 0u);
  BOOST_CHECK(ac->getFormattedString().find("Most Recent Events (5):") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(term_reporting_must_be_boolean) {
  CastApp app;
  InProcessComms comms("pCast");
  std::string bad = "TERM_REPORTING = maybe\nProcessConfig = pCast\n{\n  AppTick = 4\n}\n";
  BOOST_REQUIRE(app.StartUp("pCast", MissionFile::fromString(bad, "b.moos"), comms));
  auto ac = app.MakeAppCast();
  BOOST_REQUIRE(ac && ac->getConfigWarningCount() == 1);
  BOOST_CHECK(ac->getConfigWarnings()[0].find("TERM_REPORTING") != std::string::npos);
}
