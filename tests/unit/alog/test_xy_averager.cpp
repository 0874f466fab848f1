#include <boost/test/unit_test.hpp>
#include <sstream>

#include "XYAverager.h"

// The users guide's example (population standard deviation).
BOOST_AUTO_TEST_CASE(guide_example) {
  XYAverager a;
  for (const char* l :
       {"2 289.09", "1 357.331", "2 287.762", " 1   358.505 ", "2 289.645", "1 358.952", ""}) {
    BOOST_TEST(a.addLine(l));
  }
  BOOST_TEST(!a.addLine("1 x"));
  std::ostringstream os;
  a.print(os, false);
  BOOST_TEST(os.str() ==
             "1 358.263 357.331 358.952 0.683596\n"
             "2 288.832 287.762 289.645 0.790028\n");
}

BOOST_AUTO_TEST_CASE(padded_columns_and_spread) {
  XYAverager a;
  a.addLine("10 1");
  a.addLine("2 100.5");
  a.addLine("2 99.5");
  std::ostringstream padded, plain, spread;
  a.print(padded, true);
  a.print(plain, false);
  a.print(spread, true, true);
  // Up to 6 decimals, columns two blanks apart, the last one padded too (the original's).
  BOOST_TEST(padded.str() == "2   100  99.5  100.5  0.5\n10  1    1     1      0  \n");
  BOOST_TEST(plain.str() == "2 100 99.5 100.5 0.5\n10 1 1 1 0\n");
  BOOST_TEST(spread.str() == "2   100  0.5  0.5  0.5\n10  1    0    0    0  \n");
}
