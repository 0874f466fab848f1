#include <boost/test/unit_test.hpp>

#include "NamePattern.h"

BOOST_AUTO_TEST_CASE(exact_and_trailing_star) {
  NamePattern exact("NAV_X");
  BOOST_TEST(exact.matches("NAV_X"));
  BOOST_TEST(!exact.matches("NAV_XY"));
  NamePattern prefix("NAV_*");
  BOOST_TEST(prefix.matches("NAV_SPEED"));
  BOOST_TEST(!prefix.matches("DESIRED_SPEED"));
  NamePattern leading("*_SPEED");  // documented: no effect
  BOOST_TEST(!leading.matches("NAV_SPEED"));
}

BOOST_AUTO_TEST_CASE(entries_match_on_var_or_source) {
  NamePatternList list;
  list.add("pHelmIvP");
  BOOST_TEST(list.matchesEntry("WFLAG", "pHelmIvP:38:waypt_survey"));
  BOOST_TEST(!list.matchesEntry("NAV_X", "uSimMarineV22"));
  NamePatternList copy = list;  // patterns survive copies
  BOOST_TEST(copy.matchesEntry("X", "pHelmIvP"));
}
