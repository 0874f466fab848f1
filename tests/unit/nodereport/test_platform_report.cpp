#include <boost/test/unit_test.hpp>

#include "MissionHashOdometer.h"
#include "PlatformReport.h"

BOOST_AUTO_TEST_CASE(guide_battery_and_breach_example) {
  PlatformReport p;
  std::string why;
  BOOST_TEST(p.addInput("ACME_BATT_LEVEL, gap=300, alias=BATTERY_LEVEL", why));
  BOOST_TEST(p.addInput("PAYLOAD_BREACH", why));
  BOOST_TEST(!p.addInput("X, gap=-1", why));
  BOOST_TEST(!p.addInput("X, colour=red", why));
  BOOST_TEST(!p.makeReport("alpha", 1273510720.99));  // nothing received yet
  p.onMail("ACME_BATT_LEVEL", "97.3");
  p.onMail("PAYLOAD_BREACH", "false");
  BOOST_TEST(*p.makeReport("alpha", 1273510720.99) ==
             "platform=alpha,utc_time=1273510720.99,BATTERY_LEVEL=97.3,PAYLOAD_BREACH=false");
  p.onMail("ACME_BATT_LEVEL", "96.1");  // changed, but its 300 s gap has not passed
  BOOST_TEST(!p.makeReport("alpha", 1273510730));
  p.onMail("PAYLOAD_BREACH", "true");  // gap 0: reported at once
  BOOST_TEST(*p.makeReport("alpha", 1273510731) ==
             "platform=alpha,utc_time=1273510731.00,PAYLOAD_BREACH=true");
  BOOST_TEST(*p.makeReport("alpha", 1273511100) ==
             "platform=alpha,utc_time=1273511100.00,BATTERY_LEVEL=96.1");
}

BOOST_AUTO_TEST_CASE(mission_hash_extent) {
  MissionHashOdometer o;
  BOOST_TEST(!o.onPosition(0, 0));  // no hash yet
  BOOST_TEST(!o.onMissionHash("utc=1"));
  BOOST_TEST(o.onMissionHash("mhash=221119-1412M-GOLD-EPIC,utc=1668880538.69"));
  BOOST_TEST(!o.onPosition(0, 0));
  BOOST_TEST(*o.onPosition(2.6, 0) == "mhash=221119-1412M-GOLD-EPIC,ext=2.6");
  BOOST_TEST(!o.onPosition(1, 0));  // closer again: no new maximum
  BOOST_TEST(*o.onPosition(0, 3.9) == "mhash=221119-1412M-GOLD-EPIC,ext=3.9");
  BOOST_TEST(o.onMissionHash("mhash=221119-1413E-MAIN-KHAN,utc=1668880600"));
  BOOST_TEST(*o.onPosition(0, 3.9) == "mhash=221119-1413E-MAIN-KHAN,ext=3.9");
}
