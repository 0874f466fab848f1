#include <boost/test/unit_test.hpp>

#include "ValueLayout.h"
#include "ValueText.h"

BOOST_AUTO_TEST_CASE(truncation_marks_the_cut) {
  BOOST_CHECK_EQUAL(truncateValue("abcdefghijkl", 10), "abcdefghij...");
  BOOST_CHECK_EQUAL(truncateValue("abc", 10), "abc");
}

BOOST_AUTO_TEST_CASE(wrapping_splits_into_lines) {
  auto lines = wrapValue("abcdefghijk", 4);
  BOOST_REQUIRE_EQUAL(lines.size(), 3u);
  BOOST_CHECK_EQUAL(lines[2], "ijk");
  BOOST_CHECK_EQUAL(wrapValue("", 4).size(), 1u);
}

BOOST_AUTO_TEST_CASE(value_text_per_type) {
  BOOST_CHECK_EQUAL(valueText(CMOOSMsg(MOOS_NOTIFY, "X", 98.6)), "98.6");
  BOOST_CHECK_EQUAL(valueText(CMOOSMsg(MOOS_NOTIFY, "X", -10.0)), "-10");
  BOOST_CHECK_EQUAL(valueText(CMOOSMsg(MOOS_NOTIFY, "X", std::string("a\nb"))), "\"a\\nb\"");
  const char data[] = "abc";
  CMOOSMsg b(MOOS_NOTIFY, "X", static_cast<const void*>(data), 3);
  BOOST_CHECK_EQUAL(valueText(b), "<binary 3 bytes>");
  BOOST_CHECK_EQUAL(timeText(7.771), "7.77");
  BOOST_CHECK_EQUAL(timeText(-1), "n/a");
}
