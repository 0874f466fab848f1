#define BOOST_TEST_MODULE macro_expander
#include <boost/test/unit_test.hpp>
#include <map>

#include "MacroExpander.h"

namespace {
MacroLookup lookupIn(const std::map<std::string, std::string>& values) {
  return [values](const std::string& name) -> std::optional<std::string> {
    auto it = values.find(name);
    if (it == values.end()) return std::nullopt;
    return it->second;
  };
}
}  // namespace

BOOST_AUTO_TEST_CASE(expands_both_bracket_forms) {
  auto lookup = lookupIn({{"GRADE", "pass"}, {"ODOMETRY", "1451"}});
  BOOST_TEST(expandMacros("result=$[GRADE]", lookup) == "result=pass");
  BOOST_TEST(expandMacros("odometry=${ODOMETRY}", lookup) == "odometry=1451");
  BOOST_TEST(expandMacros("$[GRADE]/$[ODOMETRY]$[GRADE]", lookup) == "pass/1451pass");
}

BOOST_AUTO_TEST_CASE(unknown_and_malformed_macros_stay_as_written) {
  auto lookup = lookupIn({{"A", "1"}});
  BOOST_TEST(expandMacros("x=$[NOPE] y=$[A]", lookup) == "x=$[NOPE] y=1");
  BOOST_TEST(expandMacros("$[A", lookup) == "$[A");
  BOOST_TEST(expandMacros("$[] $ [A] $(A)", lookup) == "$[] $ [A] $(A)");
  BOOST_TEST(expandMacros("", lookup) == "");
  BOOST_TEST(expandMacros("$", lookup) == "$");
}

BOOST_AUTO_TEST_CASE(lists_macro_names_once_in_order) {
  const auto names = macroNames("a=$[X] b=${Y} c=$[X] d=$[Z");
  BOOST_TEST(names == (std::vector<std::string>{"X", "Y"}), boost::test_tools::per_element());
}
