// The range rules of uFldNodeComms (users guide 95.2-95.4, equations 12-15).
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "CommsRange.h"

namespace {
const CommsRangeRule kRule{100, 30};
}

// Inventory D11: stealth 0.5 and earange 2 cancel out; stealth 0.5 alone halves the range.
BOOST_AUTO_TEST_CASE(stealth_and_earange_scale_the_comms_range) {
  BOOST_TEST(messageReaches(kRule, 99, 0.5, 2));
  BOOST_TEST(!messageReaches(kRule, 101, 0.5, 2));
  BOOST_TEST(messageReaches(kRule, 49, 0.5, 1));
  BOOST_TEST(!messageReaches(kRule, 51, 0.5, 1));
  BOOST_TEST(messageReaches(kRule, 149, 1, 1.5));
  BOOST_TEST(!messageReaches(kRule, 100, 1, 1));  // strictly less than the range
}

BOOST_AUTO_TEST_CASE(reports_also_pass_inside_the_critical_range) {
  // Equation 13: range < max(comms * stealth, critical) = max(50, 30).
  BOOST_TEST(reportReaches(kRule, 45, 0.5, 1, true));
  BOOST_TEST(!reportReaches(kRule, 55, 0.5, 1, true));
  const CommsRangeRule tight{20, 30};
  BOOST_TEST(reportReaches(tight, 25, 1, 1, true));
  BOOST_TEST(!messageReaches(tight, 25, 1, 1));  // the critical range is for reports only
}

BOOST_AUTO_TEST_CASE(groups_hold_reports_back_outside_the_critical_range_only) {
  BOOST_TEST(!reportReaches(kRule, 60, 1, 1, false));
  BOOST_TEST(reportReaches(kRule, 20, 1, 1, false));
}

BOOST_AUTO_TEST_CASE(factors_are_clamped_to_the_listed_ranges) {
  BOOST_TEST(clampStealth(1.5) == 1.0);
  BOOST_TEST(clampStealth(-1) == 0.0);
  BOOST_TEST(clampEarange(0.5) == 1.0);
  BOOST_TEST(clampEarange(40) == 10.0);
  BOOST_TEST(std::abs(effectiveCommsRange(kRule, 0.8, 4.5) - 360.0) < 1e-9);
}

BOOST_AUTO_TEST_CASE(vehicle_factor_strings_parse) {
  auto s = parseVehicleFactor("vname=alpha, stealth=0.75", "stealth");
  BOOST_REQUIRE(s);
  BOOST_TEST(s->first == "ALPHA");
  BOOST_TEST(s->second == 0.75);
  BOOST_TEST(!parseVehicleFactor("vname=alpha, earange=1.5", "stealth"));
  BOOST_TEST(!parseVehicleFactor("stealth=0.5", "stealth"));
  BOOST_TEST(!parseVehicleFactor("vname=alpha, stealth=much", "stealth"));
}

BOOST_AUTO_TEST_CASE(shared_reports_setting_is_true_false_or_seconds) {
  BOOST_TEST(*parseSharedReportsInterval("true") == 0.1);
  BOOST_TEST(*parseSharedReportsInterval("FALSE") == -1.0);
  BOOST_TEST(*parseSharedReportsInterval("0.5") == 0.5);
  BOOST_TEST(!parseSharedReportsInterval("-2"));
  BOOST_TEST(!parseSharedReportsInterval("often"));
}
