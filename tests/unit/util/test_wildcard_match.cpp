#include <boost/test/unit_test.hpp>

#include "WildcardMatch.h"

BOOST_AUTO_TEST_CASE(star_and_question_mark) {
  BOOST_CHECK(wildcardMatch("*", ""));
  BOOST_CHECK(wildcardMatch("*", "ANYTHING"));
  BOOST_CHECK(wildcardMatch("GPS_*", "GPS_X"));
  BOOST_CHECK(wildcardMatch("GPS_*", "GPS_"));
  BOOST_CHECK(!wildcardMatch("GPS_*", "GPX_X"));
  BOOST_CHECK(wildcardMatch("?NAV", "pNAV"));
  BOOST_CHECK(!wildcardMatch("?NAV", "NAV"));
  BOOST_CHECK(!wildcardMatch("?NAV", "pxNAV"));
  BOOST_CHECK(wildcardMatch("*_VAR", "S_VAR"));
  BOOST_CHECK(wildcardMatch("probe*", "probe_sync"));
  BOOST_CHECK(wildcardMatch("a*b*c", "aXXbYYbZc"));
  BOOST_CHECK(!wildcardMatch("a*b*c", "aXXbYYbZ"));
  BOOST_CHECK(wildcardMatch("**", "x"));
  BOOST_CHECK(wildcardMatch("*?", "x"));
  BOOST_CHECK(!wildcardMatch("*?", ""));
}

BOOST_AUTO_TEST_CASE(exact_and_case_sensitive) {
  BOOST_CHECK(wildcardMatch("DB_TIME", "DB_TIME"));
  BOOST_CHECK(!wildcardMatch("DB_TIME", "db_time"));
  BOOST_CHECK(!wildcardMatch("", "X"));
  BOOST_CHECK(wildcardMatch("", ""));
  BOOST_CHECK(hasWildcard("A*"));
  BOOST_CHECK(!hasWildcard("ABC"));
}

BOOST_AUTO_TEST_CASE(hostile_pattern_finishes) {
  std::string text(5000, 'a');
  std::string pattern;
  for (int i = 0; i < 50; ++i) pattern += "*a";
  pattern += "b";
  BOOST_CHECK(!wildcardMatch(pattern, text));
}
