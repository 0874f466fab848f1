#include <boost/test/unit_test.hpp>

#include "DuplicationFilter.h"
#include "InfoBuffer.h"
#include "VarDataPair.h"

BOOST_AUTO_TEST_CASE(values_times_and_deltas) {
  InfoBuffer b;
  b.setCurrTime(10);
  b.setValue("NAV_X", 1.0);
  b.setValue("NAV_X", 2.0);
  b.setValue("MSG", "hi");
  bool ok = false;
  BOOST_CHECK_EQUAL(b.dQuery("NAV_X", ok), 2.0);
  BOOST_CHECK(ok);
  b.sQuery("NAV_X", ok);
  BOOST_CHECK(!ok);  // wrong type
  BOOST_CHECK_EQUAL(b.tQuery("NAV_X"), 0.0);
  BOOST_CHECK_EQUAL(b.tQuery("NOPE"), -1.0);
  auto deltas = b.dQueryDeltas("NAV_X", ok);
  BOOST_CHECK((deltas == std::vector<double>{1.0, 2.0}));
  b.setCurrTime(12.5);
  BOOST_CHECK_EQUAL(b.tQuery("NAV_X"), 2.5);
  b.clearDeltaVectors();
  BOOST_CHECK(b.dQueryDeltas("NAV_X", ok).empty());
  BOOST_CHECK(ok);
  BOOST_CHECK_EQUAL(b.dQuery("NAV_X", ok), 2.0);  // the latest value stays
  b.setValue("NAV_X", "now a string");
  BOOST_CHECK_EQUAL(b.sQuery("NAV_X", ok), "now a string");
  BOOST_CHECK(b.lookup("NAV_X")->isString());
  BOOST_CHECK(!b.lookup("NOPE"));
}

BOOST_AUTO_TEST_CASE(flags_parse) {
  auto p = VarDataPair::parseFlag("RETURN = true");
  BOOST_REQUIRE(p);
  BOOST_CHECK_EQUAL(p->var, "RETURN");
  BOOST_CHECK(p->is_string);
  BOOST_CHECK_EQUAL(p->sval, "true");
  p = VarDataPair::parseFlag("COUNT=3.5");
  BOOST_REQUIRE(p);
  BOOST_CHECK(!p->is_string);
  BOOST_CHECK_EQUAL(p->dval, 3.5);
  p = VarDataPair::parseFlag("Q = \"3\"");
  BOOST_REQUIRE(p);
  BOOST_CHECK(p->is_string);
  BOOST_CHECK(!VarDataPair::parseFlag("no pair"));
  BOOST_CHECK(!VarDataPair::parseFlag("= 3"));
}

BOOST_AUTO_TEST_CASE(duplication_filter_keys) {
  DuplicationFilter f;
  auto foo = VarDataPair::make("FOO", "bar");
  BOOST_CHECK(f.pass("a", foo));
  BOOST_CHECK(!f.pass("a", foo));
  BOOST_CHECK(f.pass("b", foo));  // another behavior: another key
  auto keyed = VarDataPair::make("FOO", "bar", "k");
  BOOST_CHECK(f.pass("a", keyed));
  auto rep = VarDataPair::make("FOO", "bar", "repeatable");
  BOOST_CHECK(f.pass("a", rep));
  BOOST_CHECK(f.pass("a", rep));
  BOOST_CHECK(!f.pass("a", VarDataPair::make("FOO", "bar")));
  BOOST_CHECK(f.pass("a", VarDataPair::make("FOO", 1.0)));
  BOOST_CHECK(f.pass("a", VarDataPair::make("FOO", "1")));  // type matters
  f.clear();
  BOOST_CHECK(f.pass("a", foo));
}
