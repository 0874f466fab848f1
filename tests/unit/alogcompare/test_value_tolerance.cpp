#include <boost/test/unit_test.hpp>

#include "ValueTolerance.h"

BOOST_AUTO_TEST_CASE(exact_by_default) {
  ValueTolerance exact;
  BOOST_CHECK(exact.valuesMatch("true", "true"));
  BOOST_CHECK(!exact.valuesMatch("true", "false"));
  BOOST_CHECK(exact.valuesMatch("60,-40", "60,-40"));
  BOOST_CHECK(!exact.valuesMatch("60,-40", "60,-40.5"));
  // Numbers compare as numbers: the original logs 1.00000 where we may post 1.
  BOOST_CHECK(exact.valuesMatch("1.00000", "1"));
}

BOOST_AUTO_TEST_CASE(numbers_inside_text_within_a_tolerance) {
  ValueTolerance half;
  BOOST_REQUIRE(half.parse("0.5"));
  BOOST_CHECK(half.valuesMatch("151.565,-44.17", "151.2,-44"));
  BOOST_CHECK(!half.valuesMatch("151.565,-44.17", "151.565,-45"));
  BOOST_CHECK(half.valuesMatch("speed=3,time=368.361", "speed=3,time=368.7"));
  BOOST_CHECK(!half.valuesMatch("speed=3,time=368.361", "speed=3,tim=368.361"));  // text differs
  BOOST_CHECK(!half.valuesMatch("RCVD_3", "RCVD_3,more"));
  BOOST_CHECK(half.valuesMatch("RCVD_3", "RCVD_3.2"));
  // A dash inside a word is text, not a sign.
  BOOST_CHECK(!half.valuesMatch("waypt-2", "waypt-1"));
  BOOST_CHECK(!half.valuesMatch("waypt-2", "waypt+2"));
}

BOOST_AUTO_TEST_CASE(relative_tolerance) {
  ValueTolerance pct;
  BOOST_REQUIRE(pct.parse("3%"));
  BOOST_CHECK_EQUAL(pct.describe(), "3%");
  BOOST_CHECK(pct.valuesMatch("time=100", "time=102.9"));
  BOOST_CHECK(!pct.valuesMatch("time=100", "time=103.2"));
  BOOST_CHECK(!pct.parse("-1"));
  BOOST_CHECK(!pct.parse("lots"));
}
