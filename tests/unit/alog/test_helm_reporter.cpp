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

BOOST_AUTO_TEST_CASE(life_report_counts_posts_and_lists_distinct_events) {
  EntryMaker make;
  std::ostringstream os;
  HelmReportOptions o;
  o.life = true;
  o.colors = false;
  HelmReporter r(o, os);
  const std::string line =
      "8.9 IVPHELM_LIFE_EVENT pHelmIvP iter=0,time=2.27, bname=a, btype=BHV_X, event=spawn, "
      "seed=s,iter=1 ";
  r.add(make(line));
  r.add(make(line));
  r.finish(100);
  const std::string s = os.str();
  // Every post counts, as in the original; the table lists each event once.
  BOOST_TEST(s.find("100 lines total.\n2 life events.\n\n\n\n") == 0u);
  BOOST_TEST(s.find("Time  Iter  Event  Behavior  Behavior Type  Spawning Seed  \n"
                    "----  ----  -----  --------  -------------  ---------------\n"
                    "2.27     1  spawn  a         BHV_X          s              \n") !=
             std::string::npos);
}

BOOST_AUTO_TEST_CASE(behavior_blocks_from_the_summary_with_watch) {
  EntryMaker make;
  std::ostringstream os;
  HelmReportOptions o;
  o.behaviors = true;
  o.colors = false;
  o.watch = "b";
  o.interleaved.add("NOTE");
  HelmReporter r(o, os);
  r.add(
      make("1.00000 IVPHELM_SUMMARY pHelmIvP iter=1,active_bhvs=a$1$100$9$0$0/0$1$$,"
           "idle_bhvs=b$1$0/0 "));
  // A summary with the same names (other figures) is no change.
  r.add(make("1.50000 IVPHELM_SUMMARY pHelmIvP iter=2,active_bhvs=a$1$100$8$0$0/0$1$$ "));
  r.add(make("2.50000 NOTE src hello "));
  r.add(
      make("3.00000 IVPHELM_SUMMARY pHelmIvP iter=5,active_bhvs=b$3$100$9$0$0/0$1$$,"
           "idle_bhvs=a$3$0/0 "));
  r.finish(9);
  const std::string rule = " - - - - - - - - - - - - - - - - - - - - - - - - - -\n";
  const std::string reset = "\033[0m";
  BOOST_TEST(
      os.str() ==
      rule + "1.00000    (1) Active:    a" + reset + "\n" + "1.00000    (1) Running:   " + reset +
          "\n" + "1.00000    (1) Idle:      b             CHANGE" + reset + "\n" +
          "1.00000    (1) Disabled:               CHANGE" + reset + "\n" +
          "2.50000 NOTE src hello \n" + rule + "3.00000    (5) Active:    b             CHANGE" +
          reset + "\n" + "3.00000    (5) Running:   " + reset + "\n" +
          "3.00000    (5) Idle:      a" + reset + "\n" + "3.00000    (5) Disabled:  " + reset +
          "\n" + "\n9 lines total.\n\n\n\n");
}

BOOST_AUTO_TEST_CASE(interleaved_lines_are_cut_at_80_unless_notrunc) {
  EntryMaker make;
  const std::string line = "2.50000 NOTE src " + std::string(100, 'x') + " ";
  for (bool truncate : {true, false}) {
    std::ostringstream os;
    HelmReportOptions o;
    o.modes = true;
    o.truncate = truncate;
    o.interleaved.add("NOTE");
    HelmReporter r(o, os);
    r.add(make(line));
    BOOST_TEST(os.str() == (truncate ? line.substr(0, 80) : line) + "\n");
  }
}

BOOST_AUTO_TEST_CASE(mode_changes) {
  EntryMaker make;
  std::ostringstream os;
  HelmReportOptions o;
  o.modes = true;
  HelmReporter r(o, os);
  r.add(make("45.22130 IVPHELM_SUMMARY pHelmIvP iter=1,modes=MODE@ACTIVE:LOITERING,x=1 "));
  r.add(make("45.50000 IVPHELM_SUMMARY pHelmIvP iter=2,modes=MODE@ACTIVE:LOITERING "));
  r.add(make("92.68700 IVPHELM_SUMMARY pHelmIvP iter=3,modes=MODE@ACTIVE:STATION-KEEPING "));
  r.finish(3);
  const std::string s = os.str();
  BOOST_TEST(s.find("45.22130 Mode: ACTIVE:LOITERING\n") != std::string::npos);
  BOOST_TEST(s.find("92.68700 Mode: ACTIVE:STATION-KEEPING\n") != std::string::npos);
  BOOST_TEST(s.find("45.50000") == std::string::npos);
}
