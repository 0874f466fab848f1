#include <boost/test/unit_test.hpp>

#include "MacroTable.h"

BOOST_AUTO_TEST_CASE(forms_and_defaults) {
  MacroTable m;
  m.define("V", "abe");
  m.define("E", "");
  m.define("D", MacroTable::kDefinedMarker);
  BOOST_CHECK_EQUAL(m.expand("$(V) %(V) $(V=x) $(V:=x)").text, "abe ABE abe abe");
  BOOST_CHECK_EQUAL(m.expand("[$(E)] [$(E=x)] [$(E:=x)] [%(E:=x)]").text, "[] [] [x] [X]");
  BOOST_CHECK_EQUAL(m.expand("[$(D)] [$(D=x)] [$(D:=x)]").text, "[] [] [x]");
  BOOST_CHECK_EQUAL(m.expand("[$(U=a=b)] [$(U:=)] [%(U=dark green)]").text,
                    "[a=b] [] [DARK GREEN]");
  MacroTable::Expansion e = m.expand("$(U) and $(V)");
  BOOST_CHECK(!e.complete);
  BOOST_CHECK_EQUAL(e.text, "$(U) and abe");
}

BOOST_AUTO_TEST_CASE(late_binding_and_nesting) {
  MacroTable m;
  m.define("A", "$(B)x");
  m.define("B", "b");
  BOOST_CHECK_EQUAL(m.expand("[$(A)] [$(A)]").text, "[bx] [bx]");
  m.define("B", "c");
  BOOST_CHECK_EQUAL(m.expand("$(A)").text, "cx");
  BOOST_CHECK_EQUAL(m.expand("$(Z=$(B))").text, "c");
  BOOST_CHECK(!m.expand("$(Z=$(NOPE))").complete);
}

BOOST_AUTO_TEST_CASE(self_reference_and_literal_text) {
  MacroTable m;
  m.define("SELF", "a$(SELF)");
  BOOST_CHECK(!m.expand("$(SELF)").complete);  // stops at the substitution limit
  m.define("LOOP", "$(LOOP)");
  BOOST_CHECK(!m.expand("$(LOOP)").complete);
  m.define("B", "b");
  BOOST_CHECK_EQUAL(m.expand("$[B] ${B} %[B]").text, "$[B] ${B} %[B]");
  BOOST_CHECK(!m.expand("echo $(").complete);  // a literal `$(` counts as undefined
  BOOST_CHECK_EQUAL(m.expand("cost = 5$ or 5%").text, "cost = 5$ or 5%");
}

BOOST_AUTO_TEST_CASE(definitions) {
  MacroTable m;
  BOOST_CHECK(!m.define("A", "1"));
  BOOST_CHECK_EQUAL(m.define("A", "2").value(), "1");
  BOOST_CHECK(m.isDefined("A"));
  BOOST_CHECK(!m.isDefined("a"));  // names are case-sensitive
  BOOST_CHECK_EQUAL(m.valueOrEmpty("nope"), "");
  m.define("E", "");
  BOOST_CHECK(!m.hasValue("E"));
  m.define("D", MacroTable::kDefinedMarker);
  BOOST_CHECK(m.hasValue("D"));
}
