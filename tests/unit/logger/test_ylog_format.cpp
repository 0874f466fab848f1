#include <boost/test/unit_test.hpp>

#include "YlogFormat.h"

// Expected lines from fixtures/logs/alpha_warp10/alpha_warp10.ylog.
BOOST_AUTO_TEST_CASE(lines_as_the_original_writes_them) {
  CMOOSMsg m(MOOS_NOTIFY, "MOOS_DEBUG", std::string("pHelmIvP AllStop: clear"), 0);
  m.SetSource("pHelmIvP");
  std::string out;
  appendYlogEntry(out, 8.9369512, m);
  appendYlogEntry(out, 377.98351, m);
  BOOST_TEST(out ==
             "8.936951   MOOS_DEBUG           pHelmIvP             pHelmIvP AllStop: clear \n"
             "377.9835   MOOS_DEBUG           pHelmIvP             pHelmIvP AllStop: clear \n");
}

BOOST_AUTO_TEST_CASE(newlines_are_removed_and_short_values_padded) {
  CMOOSMsg m(MOOS_NOTIFY, "MOOS_SYSTEM", std::string("a\nb"), 0);
  m.SetSource("x");
  std::string out;
  appendYlogEntry(out, 1, m);
  BOOST_TEST(out == "1          MOOS_SYSTEM          x                    ab                   \n");
}
