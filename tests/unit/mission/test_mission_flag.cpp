#include <boost/test/unit_test.hpp>

#include "MissionFlag.h"

BOOST_AUTO_TEST_CASE(parses_var_and_value) {
  auto f = MissionFlag::parse(" DEPLOY_ALL = true ");
  BOOST_REQUIRE(f);
  BOOST_TEST(f->var == "DEPLOY_ALL");
  BOOST_TEST(f->value == "true");
  BOOST_TEST(f->text() == "DEPLOY_ALL=true");
  BOOST_TEST(!f->numberValue(f->value));
  auto g = MissionFlag::parse("DIST = $[ODOMETRY]");
  BOOST_REQUIRE(g);
  BOOST_TEST(g->value == "$[ODOMETRY]");
  auto h = MissionFlag::parse("SCORE=a=b");  // the value may hold '='
  BOOST_REQUIRE(h);
  BOOST_TEST(h->value == "a=b");
}

BOOST_AUTO_TEST_CASE(numbers_post_as_doubles_unless_quoted) {
  auto n = MissionFlag::parse("COUNT = 12.5");
  BOOST_REQUIRE(n);
  BOOST_TEST(n->numberValue(n->value).value_or(0) == 12.5);
  auto q = MissionFlag::parse("COUNT = \"12.5\"");
  BOOST_REQUIRE(q);
  BOOST_TEST(q->quoted);
  BOOST_TEST(q->value == "12.5");
  BOOST_TEST(!q->numberValue(q->value));
  BOOST_TEST(!n->numberValue("12 apples"));
}

BOOST_AUTO_TEST_CASE(refuses_malformed_flags) {
  BOOST_TEST(!MissionFlag::parse("DEPLOY"));
  BOOST_TEST(!MissionFlag::parse("=true"));
  BOOST_TEST(!MissionFlag::parse("TWO WORDS=true"));
  BOOST_TEST(!MissionFlag::parse(""));
}
