#include <boost/test/unit_test.hpp>

#include "TerminalColor.h"
#include "TextTable.h"

BOOST_AUTO_TEST_CASE(columns_as_wide_as_their_widest_cell) {
  TextTable t({"A", "Bee", "C"});
  t.addRow({"long_name", "x", "value"});
  t.addRow({"s"});
  BOOST_CHECK_EQUAL(t.render(),
                    "A          Bee  C\n"
                    "---------  ---  -\n"
                    "long_name  x    value\n"
                    "s\n");
  BOOST_CHECK_EQUAL(t.rowCount(), 2u);
}

BOOST_AUTO_TEST_CASE(indent_no_rule_and_color) {
  TextTable t({"K", "V"});
  t.addRow({"a", "1"}, *colorCode("red"));
  BOOST_CHECK_EQUAL(t.render("  ", false), "  K  V\n\033[31m  a  1\033[0m\n");
}
