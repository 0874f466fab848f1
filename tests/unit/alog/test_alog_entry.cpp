#include <boost/test/unit_test.hpp>

#include "AlogEntry.h"

BOOST_AUTO_TEST_CASE(splits_a_double_entry) {
  AlogEntry e;
  const auto kind =
      parseAlogLine("3.16074         NAV_X                uSimMarineV22   0.00000      ", e);
  BOOST_TEST(static_cast<int>(kind) == static_cast<int>(AlogLineKind::Entry));
  BOOST_TEST(e.time == "3.16074");
  BOOST_TEST(e.var == "NAV_X");
  BOOST_TEST(e.src == "uSimMarineV22");
  BOOST_TEST(e.value == "0.00000      ");
  BOOST_TEST(trimmedValue(e) == "0.00000");
  BOOST_TEST(e.timestamp == 3.16074);
  BOOST_TEST(hasNumericValue(e));
}

BOOST_AUTO_TEST_CASE(string_values_keep_inner_blanks) {
  AlogEntry e;
  parseAlogLine("8.94 BHV_WARNING pHelmIvP:1:waypt_return waypt_return: No waypts given ", e);
  BOOST_TEST(e.src == "pHelmIvP:1:waypt_return");
  BOOST_TEST(trimmedValue(e) == "waypt_return: No waypts given");
  BOOST_TEST(!hasNumericValue(e));
  BOOST_TEST(sourceApp(e.src) == "pHelmIvP");
}

BOOST_AUTO_TEST_CASE(negative_times_and_empty_values) {
  AlogEntry e;
  BOOST_TEST(static_cast<int>(parseAlogLine("-1.11114 IVPHELM_BHV_RUNNING  pHelmIvP   ", e)) ==
             static_cast<int>(AlogLineKind::Entry));
  BOOST_TEST(e.timestamp == -1.11114);
  BOOST_TEST(e.value.empty());
}

BOOST_AUTO_TEST_CASE(classifies_other_lines) {
  AlogEntry e;
  BOOST_TEST(static_cast<int>(parseAlogLine("%% LOGSTART  12.5", e)) ==
             static_cast<int>(AlogLineKind::Comment));
  BOOST_TEST(static_cast<int>(parseAlogLine("   ", e)) == static_cast<int>(AlogLineKind::Blank));
  BOOST_TEST(static_cast<int>(parseAlogLine("abc NAV_X src 1", e)) ==
             static_cast<int>(AlogLineKind::Malformed));
  BOOST_TEST(static_cast<int>(parseAlogLine("12.0 NAV_X", e)) ==
             static_cast<int>(AlogLineKind::Malformed));
  BOOST_TEST(static_cast<int>(parseAlogLine("nan NAV_X src 1", e)) ==
             static_cast<int>(AlogLineKind::Malformed));
  BOOST_TEST(static_cast<int>(parseAlogLine("1e400 NAV_X src 1", e)) ==
             static_cast<int>(AlogLineKind::Malformed));
  BOOST_TEST(static_cast<int>(parseAlogLine("1.5e2 NAV_X src 1", e)) ==
             static_cast<int>(AlogLineKind::Entry));
  BOOST_TEST(e.timestamp == 150.0);
}

BOOST_AUTO_TEST_CASE(numeric_value_keeps_the_number_even_where_stod_would_throw) {
  AlogEntry e;
  double v = 0;
  parseAlogLine("2.0 X src 12.5 ", e);
  BOOST_TEST(numericValue(e, v));
  BOOST_TEST(v == 12.5);
  // A subnormal reads as a number; std::stod would throw out_of_range on it.
  parseAlogLine("2.0 X src 1e-320", e);
  BOOST_TEST(numericValue(e, v));
  BOOST_TEST(v > 0);
  parseAlogLine("2.0 X src hello", e);
  BOOST_TEST(!numericValue(e, v));
}
