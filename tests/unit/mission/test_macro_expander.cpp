#include <algorithm>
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

BOOST_AUTO_TEST_CASE(random_text_never_breaks_it) {
  // Bracket soup: expansion must terminate, keep text it does not understand, and agree
  // with macroNames on what it replaced.
  const std::string alphabet = "$[]{}AB_ x";
  unsigned seed = 12345;
  auto lookup = [](const std::string& name) -> std::optional<std::string> {
    if (name == "A") return std::string("<a>");
    return std::nullopt;
  };
  for (int n = 0; n < 20000; ++n) {
    std::string text;
    for (int i = 0, len = static_cast<int>(seed % 24); i < len; ++i) {
      seed = seed * 1103515245u + 12345u;
      text += alphabet[(seed >> 16) % alphabet.size()];
    }
    const std::string out = expandMacros(text, lookup);
    const auto names = macroNames(text);
    const bool has_a = std::find(names.begin(), names.end(), "A") != names.end();
    BOOST_REQUIRE_MESSAGE(has_a == (out.find("<a>") != std::string::npos), text);
    if (!has_a) BOOST_REQUIRE_EQUAL(out, text);
  }
}
