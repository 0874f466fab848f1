// The convoy behavior's marker tail and speed policy (guide ch. 43), with the test vectors
// the guide's text gives: the correction modes of the 20/40/50/60/80 policy, the ideal range
// as a midpoint, compression of the original policy, and the markers' life.
#include <boost/test/unit_test.hpp>

#include "ConvoyPolicy.h"
#include "ConvoyTail.h"

BOOST_AUTO_TEST_CASE(correction_modes_are_inclusive_upper_bounds) {
  ConvoyPolicy p;  // 20/40/(50)/60/80
  BOOST_CHECK(p.mode(20, 100) == ConvoyMode::FullStop);
  BOOST_CHECK(p.mode(30, 100) == ConvoyMode::Close);
  BOOST_CHECK(p.mode(50, 100) == ConvoyMode::IdealClose);
  BOOST_CHECK(p.mode(55, 100) == ConvoyMode::IdealFar);
  BOOST_CHECK(p.mode(80, 100) == ConvoyMode::Far);
  BOOST_CHECK(p.mode(81, 100) == ConvoyMode::FullLag);
  // The direct range alone asks for the safety full stop.
  BOOST_CHECK(p.mode(55, 15) == ConvoyMode::FullStop);
  BOOST_CHECK_EQUAL(convoyModeName(ConvoyMode::IdealFar), "ideal_far");
}

BOOST_AUTO_TEST_CASE(the_ideal_range_defaults_to_the_midpoint_and_order_is_checked) {
  ConvoyPolicy p;
  BOOST_CHECK_EQUAL(p.idealRange(), 50);
  p.slower = 23;
  p.faster = 27;
  p.full_stop = 2;
  p.full_lag = 40;
  BOOST_CHECK_EQUAL(p.idealRange(), 25);
  std::string why;
  BOOST_CHECK(p.valid(why));
  p.slower = 30;  // above faster
  BOOST_CHECK(!p.valid(why));
  BOOST_CHECK(why.find("below slower_convoy_range") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(compression_shrinks_every_range_but_full_stop_from_the_original) {
  ConvoyPolicy p;
  const ConvoyPolicy c = p.compressed(0.5);
  BOOST_CHECK_EQUAL(c.full_stop, 20);
  BOOST_CHECK_EQUAL(c.slower, 30);
  BOOST_CHECK_EQUAL(c.idealRange(), 35);
  BOOST_CHECK_EQUAL(c.faster, 40);
  BOOST_CHECK_EQUAL(c.full_lag, 50);
  // Capped at 0.9.
  BOOST_CHECK_EQUAL(p.compressed(2).full_lag, 20 + 60 * 0.1);
}

BOOST_AUTO_TEST_CASE(set_speeds_and_end_utilities) {
  ConvoyPolicy p;
  p.lag_speed_delta = 2;
  BOOST_CHECK_EQUAL(p.setSpeed(20, 100, 1.5), 0);
  BOOST_CHECK_CLOSE(p.setSpeed(30, 100, 1.5), 0.75, 1e-9);  // halfway up from full stop
  BOOST_CHECK_EQUAL(p.setSpeed(50, 100, 1.5), 1.5);
  BOOST_CHECK_CLOSE(p.setSpeed(70, 100, 1.5), 2.5, 1e-9);  // halfway to lead + delta
  BOOST_CHECK_EQUAL(p.setSpeed(200, 300, 1.5), 3.5);
  // The table of guide 43.5: (zero-speed, max-speed) utilities per mode.
  BOOST_CHECK((convoyEndUtilities(ConvoyMode::Close) == std::pair<double, double>{50, 0}));
  BOOST_CHECK((convoyEndUtilities(ConvoyMode::IdealClose) == std::pair<double, double>{25, 0}));
  BOOST_CHECK((convoyEndUtilities(ConvoyMode::IdealFar) == std::pair<double, double>{0, 25}));
  BOOST_CHECK((convoyEndUtilities(ConvoyMode::Far) == std::pair<double, double>{0, 50}));
  BOOST_CHECK((convoyEndUtilities(ConvoyMode::FullLag) == std::pair<double, double>{0, 75}));
}

BOOST_AUTO_TEST_CASE(markers_every_inter_mark_range_trimmed_to_the_tail_length) {
  ConvoyTail tail;
  tail.settings().inter_mark_range = 10;
  tail.settings().tail_length_max = 35;
  // The lead drives east along y=0, reporting every 4 m.
  std::vector<ConvoyMarker> dropped;
  for (int x = 0; x <= 60; x += 4)
    for (const auto& m : tail.addLeadPosition(x, 0)) dropped.push_back(m);
  // A marker at 0, then at the first reports more than 10 m on: 12, 24, 36, 48, 60.
  BOOST_REQUIRE(!tail.empty());
  BOOST_CHECK_EQUAL(tail.markers().back().x, 60);
  BOOST_CHECK_LE(tail.tailLength(), 35);
  BOOST_CHECK_EQUAL(tail.aft().x, 36);
  BOOST_REQUIRE_EQUAL(dropped.size(), 3u);
  BOOST_CHECK_EQUAL(dropped[0].x, 0);
  // Ownship 10 m behind the aft marker: convoy range = tail + 10.
  BOOST_CHECK_CLOSE(tail.convoyRange(26, 0), 24 + 10, 1e-9);
  BOOST_CHECK_CLOSE(tail.tailAngle(26, 0), 0, 1e-9);   // in line
  BOOST_CHECK_SMALL(tail.trackError(40, 0), 1e-9);     // on the tail
  BOOST_CHECK_CLOSE(tail.trackError(30, 0), 6, 1e-9);  // 6 m short of the aft marker
}

BOOST_AUTO_TEST_CASE(markers_are_captured_close_or_by_slipping_past) {
  ConvoyTail tail;
  for (int x = 0; x <= 40; x += 11) tail.addLeadPosition(x, 0);  // 0, 11, 22, 33
  BOOST_CHECK(!tail.checkCapture(-8, 0));                        // 8 m short, still ahead
  auto m = tail.checkCapture(-3, 1);                             // within the capture radius (5)
  BOOST_REQUIRE(m);
  BOOST_CHECK_EQUAL(m->id, 0u);
  // Abeam of the next marker, 6 m off its side: inside the slip radius and past it.
  m = tail.checkCapture(12, 6);
  BOOST_REQUIRE(m);
  BOOST_CHECK_EQUAL(m->x, 11);
}
