#include <boost/test/unit_test.hpp>

#include "NsplugCondition.h"

namespace {

MacroTable macros() {
  MacroTable m;
  m.define("E", "");
  m.define("D", MacroTable::kDefinedMarker);
  m.define("V", "abe");
  m.define("W", "abe");
  m.define("S", "two words");
  return m;
}

}  // namespace

BOOST_AUTO_TEST_CASE(single_clauses) {
  MacroTable m = macros();
  BOOST_CHECK(!evaluateIfdef("", m).value);
  BOOST_CHECK(!evaluateIfdef("   ", m).value);
  BOOST_CHECK(!evaluateIfdef("E", m).value);  // an empty value is not enough
  BOOST_CHECK(evaluateIfdef("D", m).value);   // the bare-definition marker is
  BOOST_CHECK(evaluateIfdef("V", m).value);
  BOOST_CHECK(!evaluateIfdef("UNDEF", m).value);
  BOOST_CHECK(evaluateIfdef("V abe", m).value);
  BOOST_CHECK(!evaluateIfdef("V Abe", m).value);  // values are case-sensitive
  BOOST_CHECK(evaluateIfdef("V W", m).value);     // VALUE names another macro
  BOOST_CHECK(evaluateIfdef("S two words", m).value);
  BOOST_CHECK(!evaluateIfdef("S two  words", m).value);
  BOOST_CHECK(evaluateIfdef("E anything", m).value);  // "" equals the undefined `anything`
  BOOST_CHECK(!evaluateIfdef("E V", m).value);
  BOOST_CHECK(!evaluateIfdef("UNDEF anything", m).value);
}

BOOST_AUTO_TEST_CASE(disjunction) {
  MacroTable m = macros();
  BOOST_CHECK(evaluateIfdef("UNDEF || V abe", m).value);
  BOOST_CHECK(evaluateIfdef("V cal || V abe", m).value);
  BOOST_CHECK(!evaluateIfdef("V cal || E", m).value);
  BOOST_CHECK(evaluateIfdef("V a|b || V abe", m).value);  // a single | is just a character
  BOOST_CHECK(!evaluateIfdef("V a|abe", m).value);
}

BOOST_AUTO_TEST_CASE(conjunction) {
  MacroTable m = macros();
  BOOST_CHECK(evaluateIfdef("E && V", m).value);  // defined is enough here
  BOOST_CHECK(!evaluateIfdef("V abe && UNDEF", m).value);
  BOOST_CHECK(evaluateIfdef("V abe && MODE survey", m).value);  // "" == "" quirk
  BOOST_CHECK(!evaluateIfdef("V abe && MODE", m).value);
  BOOST_CHECK(!evaluateIfdef("V abe && W cal", m).value);
  BOOST_CHECK(!evaluateIfdef("V abe && ", m).value);
}

BOOST_AUTO_TEST_CASE(mixed_logic_is_false) {
  MacroTable m = macros();
  IfdefCondition c = evaluateIfdef("V abe || W abe && D", m);
  BOOST_CHECK(c.mixed_logic);
  BOOST_CHECK(!c.value);
  BOOST_CHECK(!evaluateIfdef("V abe || W abe", m).mixed_logic);
}

BOOST_AUTO_TEST_CASE(ifndef) {
  MacroTable m = macros();
  BOOST_CHECK(evaluateIfndef("UNDEF", m));
  BOOST_CHECK(evaluateIfndef("UNDEF E", m));  // empty values count as absent
  BOOST_CHECK(!evaluateIfndef("UNDEF D", m));
  BOOST_CHECK(!evaluateIfndef("V", m));
  BOOST_CHECK(!evaluateIfndef("", m));
  BOOST_CHECK(!evaluateIfndef("  ", m));
}
