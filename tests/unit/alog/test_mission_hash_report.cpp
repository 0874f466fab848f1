#include <boost/test/unit_test.hpp>

#include "AlogEntryLines.h"
#include "MissionHashReport.h"

BOOST_AUTO_TEST_CASE(hash_with_longest_odometry_wins) {
  EntryMaker make;
  MissionHashReport r;
  r.add(make("0.5 DB_UPTIME MOOSDB_abe 1.0 "));
  r.add(make("1.0 MISSION_HASH uMayFinish mhash=FIRST,utc=1687831252.73 "));
  r.add(make("1.5 NAV_SPEED uSimMarineV22 1.0 "));
  r.add(make("2.0 NAV_X uSimMarineV22 0.0 "));
  r.add(make("2.0 NAV_Y uSimMarineV22 0.0 "));
  r.add(make("3.0 NAV_X uSimMarineV22 3.0 "));
  r.add(make("3.0 NAV_Y uSimMarineV22 4.0 "));
  r.add(make("4.0 MISSION_HASH pShare mhash=SECOND,utc=1687831299.00 "));
  r.add(make("5.0 NAV_X uSimMarineV22 4.0 "));
  r.add(make("5.0 NAV_Y uSimMarineV22 4.0 "));
  // Drifting at rest adds no distance.
  r.add(make("6.0 NAV_SPEED uSimMarineV22 0.0 "));
  r.add(make("73.2 NAV_X uSimMarineV22 9.0 "));
  r.add(make("73.2 NAV_Y uSimMarineV22 9.0 "));
  r.add(make("80.0 DB_TIME MOOSDB_abe 1.0 "));
  const MissionHashSummary s = r.summary();
  BOOST_TEST(s.mhash == "FIRST");
  BOOST_TEST(s.utc == "1687831252.73");
  BOOST_TEST(s.odometry == 6.0);
  // The duration is the time of the last position, as the original reports it.
  BOOST_TEST(s.duration == 73.2);
  BOOST_TEST(s.name == "abe");
  BOOST_TEST(MissionHashReport::xhash(s) == "ABE-073S-006M");
}

BOOST_AUTO_TEST_CASE(shoreside_is_shortened) {
  EntryMaker make;
  MissionHashReport r;
  r.add(make("0.5 DB_UPTIME MOOSDB_shoreside 1.0 "));
  BOOST_TEST(r.summary().name == "shore");
}
