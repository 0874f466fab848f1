#include <boost/test/unit_test.hpp>

#include "MBUtils.h"

BOOST_AUTO_TEST_CASE(bite_and_parse) {
  std::string s = " speed = 2.0 ";
  BOOST_CHECK_EQUAL(biteStringX(s, '='), "speed");
  BOOST_CHECK_EQUAL(s, "2.0");
  std::string none = "abc";
  BOOST_CHECK_EQUAL(biteString(none, ','), "abc");
  BOOST_CHECK_EQUAL(none, "");
  auto parts = parseString("a,b,,c", ',');
  BOOST_REQUIRE_EQUAL(parts.size(), 4u);
  BOOST_CHECK_EQUAL(parts[2], "");
  auto q = parseStringQ("pts={1,2:3,4},label=\"a,b\",x=1", ',');
  BOOST_REQUIRE_EQUAL(q.size(), 3u);
  BOOST_CHECK_EQUAL(q[0], "pts={1,2:3,4}");
  BOOST_CHECK_EQUAL(q[1], "label=\"a,b\"");
}

BOOST_AUTO_TEST_CASE(numbers_and_booleans) {
  BOOST_CHECK(isNumber("3.5"));
  BOOST_CHECK(isNumber(" -1e-05 "));
  BOOST_CHECK(!isNumber("3.5x"));
  BOOST_CHECK(!isNumber("nan"));
  BOOST_CHECK(!isNumber(""));
  bool b = false;
  BOOST_CHECK(setBooleanOnString(b, "TRUE") && b);
  BOOST_CHECK(!setBooleanOnString(b, "maybe"));
  double d = 0;
  BOOST_CHECK(!setPosDoubleOnString(d, "0"));
  BOOST_CHECK(setNonNegDoubleOnString(d, "0") && d == 0);
  BOOST_CHECK_EQUAL(doubleToStringX(2.50000, 5), "2.5");
  BOOST_CHECK_EQUAL(doubleToStringX(3.0, 2), "3");
  BOOST_CHECK_EQUAL(doubleToString(1.5, 2), "1.50");
}

BOOST_AUTO_TEST_CASE(tokens) {
  std::string s = "AppPattern=probe*,VarPattern=*_VAR,Interval=0.5";
  BOOST_CHECK_EQUAL(tokStringParse(s, "VarPattern", ',', '='), "*_VAR");
  BOOST_CHECK_EQUAL(tokDoubleParse(s, "interval", ',', '='), 0.5);
  std::string v;
  BOOST_CHECK(!tokParse(s, "Missing", ',', '=', v));
  BOOST_CHECK(MOOSStrCmp("AppTick", "APPTICK"));
  BOOST_CHECK_EQUAL(findReplace("a$(X)b$(X)", "$(X)", "1"), "a1b1");
}
