#include <boost/test/unit_test.hpp>
#include <sstream>

#include "AlogEntryLines.h"
#include "HelmReporter.h"

BOOST_AUTO_TEST_CASE(life_event_fields) {
  LifeEvent e;
  BOOST_REQUIRE(
      parseLifeEvent("iter=0,time=2.27, bname=waypt_survey, btype=BHV_Waypoint, event=spawn, "
                     "seed=helm_startup,iter=1",
                     e));
  BOOST_TEST(e.time == "2.27");
  BOOST_TEST(e.iter == "1");
  BOOST_TEST(e.behavior == "waypt_survey");
  BOOST_TEST(e.type == "BHV_Waypoint");
  BOOST_TEST(!parseLifeEvent("nothing here", e));
}

BOOST_AUTO_TEST_CASE(life_report_drops_resent_copies) {
  EntryMaker make;
  std::ostringstream os;
  HelmReporter r(HelmReportOptions{HelmReport::Life, false, "", {}}, os);
  const std::string line =
      "8.9 IVPHELM_LIFE_EVENT pHelmIvP iter=0,time=2.27, bname=a, btype=BHV_X, event=spawn, "
      "seed=s,iter=1 ";
  r.add(make(line));
  r.add(make(line));
  r.finish(100);
  BOOST_TEST(os.str().find("1 life events.") != std::string::npos);
  BOOST_TEST(os.str().find("2.27  1     spawn  a         BHV_X          s") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(behavior_blocks_per_iteration_with_watch) {
  EntryMaker make;
  std::ostringstream os;
  HelmReportOptions o{HelmReport::Behaviors, false, "b", {}};
  o.interleaved.add("NOTE");
  HelmReporter r(o, os);
  r.add(make("1.0 IVPHELM_ITER pHelmIvP 1 "));
  r.add(make("1.0 IVPHELM_BHV_ACTIVE pHelmIvP a "));
  r.add(make("1.0 IVPHELM_BHV_IDLE pHelmIvP b "));
  r.add(make("2.0 IVPHELM_ITER pHelmIvP 2 "));
  r.add(make("2.5 NOTE src hello "));
  r.add(make("3.0 IVPHELM_BHV_ACTIVE pHelmIvP b "));
  r.add(make("3.0 IVPHELM_BHV_IDLE pHelmIvP a "));
  r.finish(9);
  const std::string s = os.str();
  BOOST_TEST(s.find("1.000 (1) Active: a\n") != std::string::npos);
  BOOST_TEST(s.find("1.000 (1) Idle: b CHANGE\n") != std::string::npos);
  BOOST_TEST(s.find("2.500      NOTE      src hello\n") != std::string::npos);
  BOOST_TEST(s.find("3.000 (2) Active: b CHANGE\n") != std::string::npos);
  BOOST_TEST(s.find("9 lines total.") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(mode_changes) {
  EntryMaker make;
  std::ostringstream os;
  HelmReporter r(HelmReportOptions{HelmReport::Modes, false, "", {}}, os);
  r.add(make("45.2213 IVPHELM_SUMMARY pHelmIvP iter=1,modes=ACTIVE:LOITERING,x=1 "));
  r.add(make("45.5 IVPHELM_SUMMARY pHelmIvP iter=2,modes=ACTIVE:LOITERING "));
  r.add(make("92.687 IVPHELM_SUMMARY pHelmIvP iter=3,modes=ACTIVE:STATION-KEEPING "));
  r.finish(3);
  const std::string s = os.str();
  BOOST_TEST(s.find("45.221 Mode: ACTIVE:LOITERING\n") != std::string::npos);
  BOOST_TEST(s.find("92.687 Mode: ACTIVE:STATION-KEEPING\n") != std::string::npos);
  BOOST_TEST(s.find("45.500") == std::string::npos);
}
