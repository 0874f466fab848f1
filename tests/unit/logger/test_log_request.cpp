#include <boost/test/unit_test.hpp>

#include "LogRequest.h"

BOOST_AUTO_TEST_CASE(variable_alone_gets_the_default_period) {
  std::string why;
  auto r = parseLogRequest("NAV_X", why);
  BOOST_REQUIRE(r);
  BOOST_TEST(r->var == "NAV_X");
  BOOST_TEST(r->period == 2.0);
  BOOST_TEST(r->sync);
  BOOST_TEST(!r->monitor);
}

BOOST_AUTO_TEST_CASE(period_and_flags) {
  std::string why;
  auto r = parseLogRequest(" NAV_Y @ 0.5 , NOSYNC, MONITOR ", why);
  BOOST_REQUIRE(r);
  BOOST_TEST(r->var == "NAV_Y");
  BOOST_TEST(r->period == 0.5);
  BOOST_TEST(!r->sync);
  BOOST_TEST(r->monitor);
}

BOOST_AUTO_TEST_CASE(period_reads_like_atof) {
  std::string why;
  auto r = parseLogRequest("X@0NOSYNC", why);
  BOOST_REQUIRE(r);
  BOOST_TEST(r->period == 0.0);
  BOOST_TEST(!r->sync);
  r = parseLogRequest("X@", why);
  BOOST_REQUIRE(r);
  BOOST_TEST(r->period == 0.0);
  r = parseLogRequest("X@-3", why);
  BOOST_REQUIRE(r);
  BOOST_TEST(r->period == 0.0);
}

BOOST_AUTO_TEST_CASE(flags_are_upper_case_only) {
  std::string why;
  auto r = parseLogRequest("X @ 1, nosync", why);
  BOOST_REQUIRE(r);
  BOOST_TEST(r->sync);
}

BOOST_AUTO_TEST_CASE(no_variable_is_refused) {
  std::string why;
  BOOST_TEST(!parseLogRequest("@ 0.2", why));
  BOOST_TEST(!why.empty());
  BOOST_TEST(!parseLogRequest("   ", why));
}
