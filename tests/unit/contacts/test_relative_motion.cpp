// Range and bearing rates, relative bearings and extrapolation with decay: the plane
// geometry contact behaviors and the contact manager reason with.
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "ContactRelation.h"
#include "DecayWindow.h"
#include "RelativeMotion.h"

BOOST_AUTO_TEST_CASE(head_on_vehicles_close_at_their_summed_speed) {
  const MotionState os{0, 0, 0, 2};      // north at 2 m/s
  const MotionState cn{0, 100, 180, 3};  // south at 3 m/s, 100 m ahead
  BOOST_CHECK_CLOSE(rangeBetween(os, cn), 100, 1e-9);
  BOOST_CHECK_CLOSE(rangeRate(os, cn), -5, 1e-9);
  BOOST_CHECK_SMALL(bearingRate(os, cn), 1e-12);  // constant bearing, decreasing range
  BOOST_CHECK_SMALL(relativeBearing(os, cn.x, cn.y), 1e-9);
  BOOST_CHECK_CLOSE(speedTowards(cn, os.x, os.y), 3, 1e-9);
}

BOOST_AUTO_TEST_CASE(a_contact_crossing_ahead_draws_left_or_right) {
  const MotionState os{0, 0, 0, 0};
  // 100 m north, heading east at 2 m/s: the bearing from ownship swings clockwise at
  // v/r rad/s.
  const MotionState cn{0, 100, 90, 2};
  BOOST_CHECK_CLOSE(bearingRate(os, cn), 2.0 / 100 * 180 / M_PI, 1e-9);
  BOOST_CHECK_SMALL(rangeRate(os, cn), 1e-12);
  // Seen from the east-bound contact, ownship (south of it) is abeam to starboard.
  BOOST_CHECK_CLOSE(relativeBearing(cn, os.x, os.y), 90, 1e-9);
}

BOOST_AUTO_TEST_CASE(contact_relation_sides_and_beams) {
  const MotionState os{0, 0, 0, 2};
  const MotionState cn{50, 50, 270, 2};  // ahead to starboard, heading west
  const ContactRelation r = ContactRelation::between(os, cn);
  BOOST_CHECK_CLOSE(r.os_cn_rel_bng, 45, 1e-9);
  BOOST_CHECK(r.cn_fore_of_os && r.cn_star_of_os && !r.cn_port_of_os && !r.cn_aft_of_os);
  // Ownship is at relative bearing 315 from the contact: ahead of its beam, to its port.
  BOOST_CHECK_CLOSE(r.cn_os_rel_bng, 315, 1e-9);
  BOOST_CHECK(r.os_fore_of_cn && r.os_port_of_cn);
  BOOST_CHECK_GT(r.roc, 0);  // closing
}

BOOST_AUTO_TEST_CASE(encounter_events_between_two_moments) {
  // Head-on, passing port to port: before, the contact is ahead slightly to port; after,
  // abaft the beam on the port side.
  const MotionState os0{0, 0, 0, 2}, cn0{-5, 20, 180, 2};
  const MotionState os1{0, 30, 0, 2}, cn1{-5, -10, 180, 2};
  const ContactRelation a = ContactRelation::between(os0, cn0);
  const ContactRelation b = ContactRelation::between(os1, cn1);
  const EncounterEvents e = encounterEvents(a, b);
  BOOST_CHECK(e.cpa);
  BOOST_CHECK(e.cn_passes_os && e.cn_passes_os_port && !e.cn_passes_os_star);
  BOOST_CHECK(e.os_passes_cn && e.os_passes_cn_port);
  BOOST_CHECK(!e.os_crosses_cn && !e.cn_crosses_os);
  BOOST_CHECK(e.has("cn_passes_os_port"));
  BOOST_CHECK(!EncounterEvents::knownTag("nonsense"));
}

BOOST_AUTO_TEST_CASE(extrapolation_holds_the_speed_then_decays_it_to_a_halt) {
  const MotionState reported{0, 0, 90, 2};  // east at 2 m/s
  DecayWindow decay;                        // 15,30, the default
  MotionState p = extrapolate(reported, 10, decay);
  BOOST_CHECK_CLOSE(p.x, 20, 1e-9);
  BOOST_CHECK_CLOSE(p.speed, 2, 1e-9);
  // Halfway through the decay: 30 m, then half the 15 s at the mean of 2 and 1 m/s.
  p = extrapolate(reported, 22.5, decay);
  BOOST_CHECK_CLOSE(p.speed, 1, 1e-9);
  BOOST_CHECK_CLOSE(p.x, 30 + 7.5 * 1.5, 1e-9);
  // From 30 s on it stops: 30 + 15 m.
  BOOST_CHECK_CLOSE(extrapolate(reported, 30, decay).x, 45, 1e-9);
  BOOST_CHECK_CLOSE(extrapolate(reported, 300, decay).x, 45, 1e-9);
  BOOST_CHECK_EQUAL(extrapolate(reported, 300, decay).speed, 0);
  // "0,0" turns extrapolation off.
  BOOST_REQUIRE(decay.set("0,0"));
  BOOST_CHECK_SMALL(extrapolate(reported, 10, decay).x, 1e-12);
}

BOOST_AUTO_TEST_CASE(decay_windows_parse) {
  DecayWindow d;
  BOOST_CHECK(d.set("30,60"));
  BOOST_CHECK_EQUAL(d.spec(), "30,60");
  BOOST_CHECK(!d.set("60,30"));
  BOOST_CHECK(!d.set("-1,3"));
  BOOST_CHECK(!d.set("abc"));
  BOOST_CHECK_EQUAL(d.spec(), "30,60");
}
