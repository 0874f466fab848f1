#include <boost/test/unit_test.hpp>

#include "LogFolderName.h"

// 2026-08-05 18:22:55 UTC: day and month are not zero-padded, the time fields are.
constexpr std::time_t kWhen = 1785954175;

BOOST_AUTO_TEST_CASE(stamp_layout_in_utc) {
  BOOST_TEST(logTimeStamp(kWhen, true) == "_5_8_2026_____18_22_55");
  BOOST_TEST(logTimeStamp(1797224733, true) == "_14_12_2026_____05_05_33");
}

BOOST_AUTO_TEST_CASE(root_name_with_and_without_stamp) {
  BOOST_TEST(logRootName("LOG_ABE", true, kWhen, true) == "LOG_ABE_5_8_2026_____18_22_55");
  BOOST_TEST(logRootName("LOG_ABE", false, kWhen, true) == "LOG_ABE");
}
