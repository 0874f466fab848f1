#include <boost/test/unit_test.hpp>
#include <string>

#include "ToolCommandLine.h"

BOOST_AUTO_TEST_CASE(first_alog_name_is_the_input_second_the_output) {
  std::string in, out;
  BOOST_TEST(!takeAlogFiles("NAV_X", in, out));
  BOOST_TEST(takeAlogFiles("a.alog", in, out));
  BOOST_TEST(takeAlogFiles("b.alog", in, out));
  BOOST_TEST(!takeAlogFiles("c.alog", in, out));
  BOOST_TEST(in == "a.alog");
  BOOST_TEST(out == "b.alog");
}

BOOST_AUTO_TEST_CASE(number_options_keep_their_minimum) {
  double v = 7;
  BOOST_TEST(numberOption("--pare_window=10", "--pare_window", 0, v));
  BOOST_TEST(v == 10);
  BOOST_TEST(!numberOption("--pare_window=-1", "--pare_window", 0, v));
  BOOST_TEST(!numberOption("--pare_window=", "--pare_window", 0, v));
  BOOST_TEST(!numberOption("--pare=10", "--pare_window", 0, v));
  BOOST_TEST(v == 10);
}

BOOST_AUTO_TEST_CASE(count_options_drop_the_fraction_and_refuse_what_a_size_t_cannot_hold) {
  size_t n = 5;
  BOOST_TEST(countOption("--cache=2.7", "--cache", 1, n));
  BOOST_TEST(n == 2u);
  BOOST_TEST(!countOption("--cache=0", "--cache", 1, n));
  BOOST_TEST(!countOption("--cache=1e30", "--cache", 1, n));
  BOOST_TEST(!countOption("--cache=inf", "--cache", 1, n));
  BOOST_TEST(n == 2u);
}
