#include <boost/test/unit_test.hpp>

#include "PokeRequest.h"

BOOST_AUTO_TEST_CASE(numeric_value_is_a_double) {
  auto p = PokeRequest::parse("TEMP=98.6");
  BOOST_REQUIRE(p);
  BOOST_CHECK_EQUAL(p->var(), "TEMP");
  PokeValue v = p->valueAt(0);
  BOOST_CHECK(v.is_double);
  BOOST_CHECK_CLOSE(v.dval, 98.6, 1e-9);
}

BOOST_AUTO_TEST_CASE(other_value_is_a_string) {
  PokeValue v = PokeRequest::parse("FOO=bar")->valueAt(0);
  BOOST_CHECK(!v.is_double);
  BOOST_CHECK_EQUAL(v.sval, "bar");
  v = PokeRequest::parse("MOTTO=such is life")->valueAt(0);
  BOOST_CHECK_EQUAL(v.sval, "such is life");
}

BOOST_AUTO_TEST_CASE(colon_equals_forces_a_string) {
  auto p = PokeRequest::parse("TEMP_STRING:=98.6");
  BOOST_REQUIRE(p);
  BOOST_CHECK_EQUAL(p->var(), "TEMP_STRING");
  BOOST_CHECK(p->forcedString());
  PokeValue v = p->valueAt(0);
  BOOST_CHECK(!v.is_double);
  BOOST_CHECK_EQUAL(v.sval, "98.6");
}

BOOST_AUTO_TEST_CASE(quotes_force_a_string) {
  PokeValue v = PokeRequest::parse("ID=\"7\"")->valueAt(0);
  BOOST_CHECK(!v.is_double);
  BOOST_CHECK_EQUAL(v.sval, "7");
}

BOOST_AUTO_TEST_CASE(value_keeps_later_equals_signs) {
  PokeValue v = PokeRequest::parse("FOOBAR=color:red,temp=blue")->valueAt(0);
  BOOST_CHECK_EQUAL(v.sval, "color:red,temp=blue");
}

BOOST_AUTO_TEST_CASE(trailing_comma_separates_pairs) {
  BOOST_CHECK_EQUAL(PokeRequest::parse("DEPLOY=true,")->valueAt(0).sval, "true");
  BOOST_CHECK(PokeRequest::parse("X=5,")->valueAt(0).is_double);
}

BOOST_AUTO_TEST_CASE(moostime_macro_in_a_string) {
  PokeValue v =
      PokeRequest::parse("FOOBAR=color:red,temp=blue,timestamp=@MOOSTIME")->valueAt(10376674605.24);
  BOOST_CHECK(!v.is_double);
  BOOST_CHECK_EQUAL(v.sval, "color:red,temp=blue,timestamp=10376674605.24");
}

BOOST_AUTO_TEST_CASE(moostime_macro_alone_is_a_double) {
  PokeValue v = PokeRequest::parse("TIME_OF_START=@MOOSTIME")->valueAt(1797223740.123456);
  BOOST_CHECK(v.is_double);
  BOOST_CHECK_CLOSE(v.dval, 1797223740.123456, 1e-12);
  // Forced to a string, it takes the text form.
  v = PokeRequest::parse("T:=@MOOSTIME")->valueAt(12.5);
  BOOST_CHECK(!v.is_double);
  BOOST_CHECK_EQUAL(v.sval, "12.50");
}

BOOST_AUTO_TEST_CASE(empty_value_is_an_empty_string) {
  PokeValue v = PokeRequest::parse("X=")->valueAt(0);
  BOOST_CHECK(!v.is_double);
  BOOST_CHECK_EQUAL(v.sval, "");
}

BOOST_AUTO_TEST_CASE(non_pairs_are_refused) {
  BOOST_CHECK(!PokeRequest::parse("alpha.moos"));
  BOOST_CHECK(!PokeRequest::parse("=5"));
  BOOST_CHECK(!PokeRequest::parse(":=5"));
  BOOST_CHECK(!PokeRequest::parse("--host=1.2.3.4"));
  BOOST_CHECK(!PokeRequest::parse("A B=3"));
}
