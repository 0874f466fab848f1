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
  // Rows line up under the original's heads.
  BOOST_TEST(r.find("AppName      MAX     AVG       >1.25   >1.50   >2.0   \n"
                    "------------------   -----      -----   -----   -----  \n"
                    "PHELMIVP     1.30    1.15      0.500   0.000   0.000\n") != std::string::npos);
  BOOST_TEST(r.find("Mission Summmary \n---------------------------\n"
                    " Collective APP_GAP: 1.12\n Collective APP_LEN: 0.60\n") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(without_iteration_data_the_collective_figures_are_nan) {
  IterGapAnalyzer a;
  std::ostringstream os;
  a.print(os);
  // The original divides by zero here; its output is kept (docs/alog-tools.md).
  BOOST_TEST(os.str().find(" Collective APP_GAP: -nan\n Collective APP_LEN: -nan\n\n") !=
             std::string::npos);
}
