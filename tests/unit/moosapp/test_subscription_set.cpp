#include <boost/test/unit_test.hpp>

#include "SubscriptionSet.h"

BOOST_AUTO_TEST_CASE(records_and_rebuilds_registrations) {
  SubscriptionSet s;
  BOOST_CHECK(!s.add("", 0));
  BOOST_CHECK(s.add("NAV_X", 0.5));
  BOOST_CHECK(s.add("NAV_X", -1));  // re-registering replaces; negative means 0
  BOOST_CHECK(s.add("GPS_*", "?NAV", 0));
  BOOST_CHECK(!s.add("GPS_*", "", 0));
  BOOST_CHECK_EQUAL(s.vars().at("NAV_X"), 0);

  auto msgs = s.registrationMessages("me");
  BOOST_REQUIRE_EQUAL(msgs.size(), 2u);
  BOOST_CHECK_EQUAL(msgs[0].GetMsgType(), MOOS_REGISTER);
  BOOST_CHECK_EQUAL(msgs[0].GetKey(), "NAV_X");
  BOOST_CHECK_EQUAL(msgs[0].GetDouble(), 0);
  BOOST_CHECK_EQUAL(msgs[1].GetMsgType(), MOOS_WILDCARD_REGISTER);
  BOOST_CHECK_EQUAL(msgs[1].GetKey(), "me");
  BOOST_CHECK_EQUAL(msgs[1].GetString(), "AppPattern=?NAV,VarPattern=GPS_*,Interval=0");

  BOOST_CHECK(s.covers("NAV_X", "anyone"));
  BOOST_CHECK(s.covers("GPS_LAT", "iNAV"));
  BOOST_CHECK(!s.covers("GPS_LAT", "pNAV2"));
  BOOST_CHECK(s.remove("NAV_X"));
  BOOST_CHECK(!s.remove("NAV_X"));
  BOOST_CHECK(s.remove("GPS_*", "?NAV"));
  BOOST_CHECK(s.empty());
}

BOOST_AUTO_TEST_CASE(wildcard_strings_use_default_stream_format) {
  // Spec §3.6: AppPattern=probe*,VarPattern=*_VAR,Interval=0.5 [seen]
  CMOOSMsg m = SubscriptionSet::wildcardMessage("*_VAR", "probe*", 0.5, "probe", true);
  BOOST_CHECK_EQUAL(m.GetString(), "AppPattern=probe*,VarPattern=*_VAR,Interval=0.5");
  CMOOSMsg u = SubscriptionSet::wildcardMessage("*_VAR", "probe*", 0.5, "probe", false);
  BOOST_CHECK_EQUAL(u.GetMsgType(), MOOS_WILDCARD_UNREGISTER);
  BOOST_CHECK_EQUAL(u.GetString(), "AppPattern=probe*,VarPattern=*_VAR,Interval=0");
  CMOOSMsg small = SubscriptionSet::wildcardMessage("A", "B", 1e-5, "x", true);
  BOOST_CHECK_EQUAL(small.GetString(), "AppPattern=B,VarPattern=A,Interval=1e-05");
}
