#include <boost/test/unit_test.hpp>

#include "ColorMap.h"
#include "TerminalColor.h"

BOOST_AUTO_TEST_CASE(only_the_five_documented_colors) {
  for (const char* c : {"red", "green", "blue", "cyan", "magenta", "RED"})
    BOOST_CHECK(colorCode(c));
  BOOST_CHECK(!colorCode("yellow"));
  ColorMap m;
  BOOST_CHECK(!m.add("NAV_X, yellow"));
  BOOST_CHECK(!m.add(", red"));
  BOOST_CHECK(m.empty());
}

BOOST_AUTO_TEST_CASE(matches_variable_source_or_community_substring) {
  ColorMap m;
  BOOST_CHECK(m.add("pHelmIvP, red"));
  BOOST_CHECK(m.add("NAV_SPEED, blue"));
  BOOST_CHECK_EQUAL(m.codeFor("DESIRED_HEADING", "pHelmIvP", "alpha"), *colorCode("red"));
  BOOST_CHECK_EQUAL(m.codeFor("NAV_SPEED", "uSim", "alpha"), *colorCode("blue"));
  BOOST_CHECK_EQUAL(m.codeFor("NAV_X", "uSim", "alpha"), "");
  BOOST_CHECK(m.add("alp, green"));
  BOOST_CHECK_EQUAL(m.codeFor("NAV_X", "uSim", "alpha"), *colorCode("green"));
}

BOOST_AUTO_TEST_CASE(colorany_picks_unused_colors) {
  ColorMap m;
  m.add("A, red");
  m.addAny("B");
  m.addAny("C");
  BOOST_CHECK_EQUAL(m.codeFor("B", "", ""), *colorCode("green"));
  BOOST_CHECK_EQUAL(m.codeFor("C", "", ""), *colorCode("blue"));
}
