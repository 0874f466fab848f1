#include <boost/test/unit_test.hpp>

#include "AlogNumber.h"

BOOST_AUTO_TEST_CASE(plain_decimals_read_as_from_chars_reads_them) {
  double v = 0;
  BOOST_TEST(parseAlogNumber("-12.34567", v));
  BOOST_TEST(v == -12.34567);
  BOOST_TEST(parseAlogNumber("17972247333.25286", v));
  BOOST_TEST(v == 17972247333.25286);
}

BOOST_AUTO_TEST_CASE(signs_exponents_and_what_is_no_number) {
  double v = 7;
  BOOST_TEST(parseAlogNumber("+2", v));
  BOOST_TEST(v == 2);
  BOOST_TEST(parseAlogNumber("1.5e3", v));
  BOOST_TEST(v == 1500);
  BOOST_TEST(parseAlogNumber("1e-320", v));  // std::stod would throw on this one
  BOOST_TEST(v > 0);
  v = 7;
  for (const char* bad : {"", "+", "-", ".", "+-5", "12s", " 1", "inf", "nan", "1e400", "0x10"})
    BOOST_TEST(!parseAlogNumber(bad, v), bad);
  BOOST_TEST(v == 7);  // left alone on failure
}
