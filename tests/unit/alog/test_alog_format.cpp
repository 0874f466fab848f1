#include <boost/test/unit_test.hpp>
#include <cstdlib>

#include "AlogFormat.h"

// Golden lines copied from a log written by the original pLogger.
BOOST_AUTO_TEST_CASE(double_entries) {
  std::string out;
  appendAlogEntry(out, 3.16074, "NAV_X", "uSimMarineV22", 0.0);
  BOOST_TEST(out == "3.16074         NAV_X                uSimMarineV22   0.00000      \n");
  out.clear();
  appendAlogEntry(out, 477.25593, "NAV_Y", "uSimMarineV22", -19.27852);
  BOOST_TEST(out == "477.25593       NAV_Y                uSimMarineV22   -19.27852    \n");
}

BOOST_AUTO_TEST_CASE(string_entries_and_overflowing_columns) {
  std::string out;
  appendAlogEntry(out, 455.88725, "MISSION", "pHelmIvP:1779:waypt_return", "complete");
  BOOST_TEST(out == "455.88725       MISSION              pHelmIvP:1779:waypt_return complete \n");
  out.clear();
  appendAlogEntry(out, 5.16901, "NAV_SPEED_OVER_GROUND", "uSimMarineV22", 0.0);
  BOOST_TEST(out == "5.16901         NAV_SPEED_OVER_GROUND uSimMarineV22   0.00000      \n");
  out.clear();
  appendAlogEntry(out, -1.11114, "X", "a", "");
  BOOST_TEST(out == "-1.11114        X                    a                \n");
}

BOOST_AUTO_TEST_CASE(header_block) {
  setenv("TZ", "UTC", 1);
  std::string out;
  appendAlogHeader(out, {"./MOOSLog_14_12_2026_____05_05_33/MOOSLog_14_12_2026_____05_05_33.alog",
                         17972247333.25286, false});
  BOOST_TEST(
      out ==
      "%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%\n"
      "%% LOG FILE:       ./MOOSLog_14_12_2026_____05_05_33/MOOSLog_14_12_2026_____05_05_33.alog\n"
      "%% FILE OPENED ON  Thu Jan  1 00:00:00 1970\n"
      "%% LOGSTART           17972247333.25286\n"
      "%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%%\n");
}

BOOST_AUTO_TEST_CASE(time_column) {
  BOOST_TEST(formatAlogTime(12.345678) == "12.34568");
  BOOST_TEST(formatAlogTime(-0.0123) == "-0.01230");
  std::string column;
  appendAlogTimeColumn(column, 12.345678);
  BOOST_TEST(column == "12.34568       ");
  column.clear();
  appendAlogTimeColumn(column, 17972247333.252861);  // wider than 15: not cut
  BOOST_TEST(column == "17972247333.25286");
}
