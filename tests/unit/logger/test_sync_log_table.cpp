#include <boost/test/unit_test.hpp>

#include "SyncLogTable.h"

namespace {
CMOOSMsg d(const std::string& key, double v) { return CMOOSMsg(MOOS_NOTIFY, key, v, 0); }
std::string cell(const std::string& text) {
  return text + std::string(18 - text.size(), ' ') + " ";
}
}  // namespace

BOOST_AUTO_TEST_CASE(header_lists_the_columns) {
  SyncLogTable t({"NAV_X", "NAV_Y"});
  std::string out;
  t.appendHeader(out, "BANNER\n", 0);
  BOOST_TEST(out == "BANNER\n%%   (1) TIME \n%%   (2) NAV_X\n%%   (3) NAV_Y\n" +
                        std::string(56, '%') + "\n" + cell("%% TIME") + cell("NAV_X") +
                        cell("NAV_Y") + "\n" + cell("%% TIME") + cell("[   0.00]") +
                        cell("[   0.00]") + "\n");
}

BOOST_AUTO_TEST_CASE(rows_hold_fresh_doubles_and_nan_otherwise) {
  SyncLogTable t({"NAV_X", "NAV_Y"});
  t.note(d("NAV_X", 12.5));
  t.note(d("OTHER", 1));
  t.note(CMOOSMsg(MOOS_NOTIFY, "NAV_Y", std::string("text"), 0));
  std::string out;
  t.appendRow(out, 1.25);
  // Labels follow the first row.
  BOOST_TEST(out.rfind(cell("1.25") + cell("12.5") + cell("NaN") + "\n", 0) == 0);
  BOOST_TEST(out.find("[   1.25]") != std::string::npos);
  out.clear();
  t.appendRow(out, 2.5);  // everything went stale after the first row
  BOOST_TEST(out == cell("2.5") + cell("NaN") + cell("NaN") + "\n");
}
