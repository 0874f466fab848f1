#include <boost/test/unit_test.hpp>

#include "WildcardSelector.h"

BOOST_AUTO_TEST_CASE(everything_is_logged_by_default_but_the_mission_file) {
  WildcardSelector s;
  BOOST_TEST((s.route("NAV_X") == WildcardRoute::Log));
  BOOST_TEST((s.route("MISSION_FILE") == WildcardRoute::Ignore));
}

BOOST_AUTO_TEST_CASE(the_mission_file_stays_out_of_the_xlog_too) {
  WildcardSelector s;
  s.setExclusionLog(true);
  s.addAcceptPatterns("MISSION_*");
  BOOST_TEST((s.route("MISSION_FILE") == WildcardRoute::Ignore));
  BOOST_TEST((s.route("MISSION_X") == WildcardRoute::Log));
  BOOST_TEST((s.route("NAV_X") == WildcardRoute::Exclude));
}

BOOST_AUTO_TEST_CASE(omit_patterns_from_several_lines) {
  WildcardSelector s;
  s.addOmitPatterns("*_STATUS, DB_VARSUMMARY");
  s.addOmitPatterns("DB_RWSUMMARY");
  BOOST_TEST((s.route("PLOGGER_STATUS") == WildcardRoute::Ignore));
  BOOST_TEST((s.route("DB_VARSUMMARY") == WildcardRoute::Ignore));
  BOOST_TEST((s.route("DB_RWSUMMARY") == WildcardRoute::Ignore));
  BOOST_TEST((s.route("DB_TIME") == WildcardRoute::Log));
  BOOST_TEST((s.route("STATUS") == WildcardRoute::Log));
}

BOOST_AUTO_TEST_CASE(accept_list_and_exclusion_log) {
  WildcardSelector s;
  s.addAcceptPatterns("NAV_?,DESIRED_*");
  s.addOmitPatterns("DESIRED_RUDDER");
  s.setExclusionLog(true);
  BOOST_TEST((s.route("NAV_X") == WildcardRoute::Log));
  BOOST_TEST((s.route("NAV_XY") == WildcardRoute::Exclude));
  BOOST_TEST((s.route("DESIRED_SPEED") == WildcardRoute::Log));
  BOOST_TEST((s.route("DESIRED_RUDDER") == WildcardRoute::Exclude));
  BOOST_TEST((s.route("nav_x") == WildcardRoute::Exclude));  // case-sensitive
}

BOOST_AUTO_TEST_CASE(first_sight_is_reported) {
  WildcardSelector s;
  bool first = false;
  s.route("A", &first);
  BOOST_TEST(first);
  s.route("A", &first);
  BOOST_TEST(!first);
}

BOOST_AUTO_TEST_CASE(decisions_follow_later_pattern_changes) {
  WildcardSelector s;
  BOOST_TEST((s.route("A_STATUS") == WildcardRoute::Log));
  s.addOmitPatterns("*_STATUS");
  BOOST_TEST((s.route("A_STATUS") == WildcardRoute::Ignore));
}
