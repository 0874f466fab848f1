#include <boost/test/unit_test.hpp>
#include <sstream>

#include "AlogEntryLines.h"
#include "IterGapAnalyzer.h"

BOOST_AUTO_TEST_CASE(tables_and_collective_figures) {
  EntryMaker make;
  IterGapAnalyzer a;
  a.add(make("1.0 PHELMIVP_ITER_GAP pHelmIvP 1.30000 "));
  a.add(make("2.0 PHELMIVP_ITER_GAP pHelmIvP 1.00000 "));
  a.add(make("2.0 PHELMIVP_ITER_LEN pHelmIvP 0.60000 "));
  a.add(make("3.0 USIMMARINE_ITER_GAP uSimMarine 1.10000 "));
  a.add(make("3.0 NAV_X uSimMarine 1.10000 "));
  std::ostringstream os;
  a.print(os);
  const std::string r = os.str();
  BOOST_TEST(r.find(">1.25") != std::string::npos);
  BOOST_TEST(r.find("PHELMIVP        1.30    1.15    0.500    0.000    0.000") !=
             std::string::npos);
  BOOST_TEST(r.find("Collective APP_GAP: 1.12") != std::string::npos);
  BOOST_TEST(r.find("Collective APP_LEN: 0.60") != std::string::npos);
}
