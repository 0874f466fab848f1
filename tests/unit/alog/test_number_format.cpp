#include <boost/test/unit_test.hpp>

#include "NumberFormat.h"

BOOST_AUTO_TEST_CASE(commas) {
  BOOST_TEST(withCommas(0) == "0");
  BOOST_TEST(withCommas(999) == "999");
  BOOST_TEST(withCommas(1000) == "1,000");
  BOOST_TEST(withCommas(64528) == "64,528");
  BOOST_TEST(withCommas(2157323) == "2,157,323");
}

BOOST_AUTO_TEST_CASE(percent) {
  BOOST_TEST(percentOf(1, 0) == "0.00");
  BOOST_TEST(percentOf(1916, 64522) == "2.97");
}
