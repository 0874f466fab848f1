// The COLREGS situation of an encounter from the two relative bearings (rules 13-17), and
// how a mode holds, is released, and turns in extremis.
#include <boost/test/unit_test.hpp>

#include "ColregsSituation.h"

namespace {

ColregsState classify(MotionState os, MotionState cn) {
  return classifyEncounter(ContactRelation::between(os, cn));
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_five_situations_and_the_cases_no_rule_covers) {
  const MotionState os{0, 0, 0, 2};
  BOOST_CHECK(classify(os, {0, 100, 180, 2}).mode == ColregsMode::HeadOn);
  BOOST_CHECK(classify(os, {5, 100, 185, 2}).mode == ColregsMode::HeadOn);
  const ColregsState give = classify(os, {60, 60, 270, 2});
  BOOST_CHECK(give.mode == ColregsMode::GiveWay);
  BOOST_CHECK_EQUAL(give.fullName(), "giveway:stern");
  BOOST_CHECK_EQUAL(classify(os, {-60, 60, 90, 2}).fullName(), "standon:port");
  BOOST_CHECK_EQUAL(classify(os, {5, 40, 0, 0.5}).fullName(), "overtaking:port");
  BOOST_CHECK_EQUAL(classify({0, 0, 0, 1}, {-5, -40, 0, 3}).fullName(), "standon:stern");
  // Already passing port to port on reciprocal courses, 30 m apart.
  BOOST_CHECK(classify(os, {-30, 100, 180, 2}).mode == ColregsMode::Cpa);
  // Opening: nothing to do by the rules.
  BOOST_CHECK(classify(os, {0, -50, 180, 2}).mode == ColregsMode::Cpa);
}

BOOST_AUTO_TEST_CASE(modes_hold_while_closing_and_are_released_when_opening) {
  const MotionState os{0, 0, 0, 2};
  ColregsState s = nextColregsState({}, ContactRelation::between(os, {0, 100, 180, 2}), false);
  BOOST_REQUIRE(s.mode == ColregsMode::HeadOn);
  BOOST_CHECK_EQUAL(s.modeId(), 60);
  // Bearings change as both turn, but the range still closes: still head-on.
  s = nextColregsState(s, ContactRelation::between(os, {-20, 40, 150, 2}), false);
  BOOST_CHECK(s.mode == ColregsMode::HeadOn);
  s = nextColregsState(s, ContactRelation::between(os, {-20, -20, 180, 2}), false);
  BOOST_CHECK(s.mode == ColregsMode::Cpa);
  BOOST_CHECK_EQUAL(s.modeId(), 50);
}

BOOST_AUTO_TEST_CASE(a_stand_on_vessel_left_too_close_acts_in_extremis) {
  const MotionState os{0, 0, 0, 2};
  ColregsState s = nextColregsState({}, ContactRelation::between(os, {-60, 60, 90, 2}), false);
  BOOST_REQUIRE(s.mode == ColregsMode::StandOn);
  s = nextColregsState(s, ContactRelation::between(os, {-30, 30, 90, 2}), true);
  BOOST_CHECK_EQUAL(s.fullName(), "inextremis:none");
  BOOST_CHECK_EQUAL(s.modeId(), 100);
  // Complete is final.
  const ColregsState done{ColregsMode::Complete, "none"};
  BOOST_CHECK(nextColregsState(done, ContactRelation::between(os, {0, 10, 180, 2}), false).mode ==
              ColregsMode::Complete);
}
