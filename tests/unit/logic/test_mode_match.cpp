#include <boost/test/unit_test.hpp>

#include "ModeMatch.h"

// The examples of guide §6.5.2 (Figure 15 hierarchy).
BOOST_AUTO_TEST_CASE(guide_examples) {
  BOOST_CHECK(modeMatch("Alpha:Echo:Sierra", "Sierra"));
  BOOST_CHECK(modeMatch("Alpha:Echo:Sierra", "Echo:Sierra"));
  BOOST_CHECK(modeMatch("Alpha:Echo:Sierra", "Alpha"));
  BOOST_CHECK(modeMatch("Sierra", "Alpha:Echo:Sierra"));
  BOOST_CHECK(modeMatch("Charlie:Foxtrot", "Charlie:Foxtrot"));
  BOOST_CHECK(!modeMatch("Alpha:Echo:Sierra", "Alpha:Sierra"));
  BOOST_CHECK(modeMatch("Active:Returning", "Active"));
  BOOST_CHECK(modeMatch("Active:Returning", "Returning"));
}

BOOST_AUTO_TEST_CASE(components_not_substrings) {
  BOOST_CHECK(!modeMatch("ACTIVE:SURVEYING", "SURVEY"));
  BOOST_CHECK(!modeMatch("INACTIVE", "ACTIVE"));
  BOOST_CHECK(!modeMatch("", "ACTIVE"));
  BOOST_CHECK(!modeMatch("ACTIVE", ""));
  BOOST_CHECK(modeMatch("active:loitering", "LOITERING"));
  BOOST_CHECK(modeMatch("ACTIVE:STATION-KEEPING", "STATION-KEEPING"));
}
