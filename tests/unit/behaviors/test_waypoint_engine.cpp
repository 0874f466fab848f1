#define BOOST_TEST_MODULE waypoint_engine
#include <boost/test/unit_test.hpp>

#include "TrackLine.h"
#include "WaypointEngine.h"
#include "XYFormatUtils.h"

using Status = WaypointEngine::Status;

namespace {

WaypointEngine engineFor(const std::string& points) {
  WaypointEngine e;
  e.setSegList(string_to_seglist(points));
  return e;
}

}  // namespace

BOOST_AUTO_TEST_CASE(capture_radius_is_strict) {
  auto e = engineFor("0,10:0,20");
  e.setCaptureRadius(3);
  e.setSlipRadius(0);
  BOOST_CHECK(e.setNextWaypoint(0, 7) == Status::InTransit);  // exactly 3 m: not yet
  BOOST_CHECK(e.setNextWaypoint(0, 7.5) == Status::Advanced);
  BOOST_CHECK_EQUAL(e.getCurrIndex(), 1u);
  BOOST_CHECK_EQUAL(e.getCaptureHits(), 1u);
  BOOST_CHECK(e.setNextWaypoint(0, 19) == Status::Completed);
  BOOST_CHECK_EQUAL(e.getCycles(), 1u);
}

BOOST_AUTO_TEST_CASE(slip_radius_counts_non_monotonic_arrival) {
  auto e = engineFor("0,10");
  e.setCaptureRadius(3);
  e.setSlipRadius(15);
  BOOST_CHECK(e.setNextWaypoint(5, 0) == Status::InTransit);   // 11.2 m
  BOOST_CHECK(e.setNextWaypoint(5, 10) == Status::InTransit);  // 5 m: closest so far
  BOOST_CHECK(e.setNextWaypoint(5, 12) == Status::Completed);  // 5.4 m: moving away
  BOOST_CHECK_EQUAL(e.getCaptureHits(), 0u);
  BOOST_CHECK_EQUAL(e.getTotalHits(), 1u);
  // Without a slip radius larger than the capture radius nothing slips.
  auto f = engineFor("0,10");
  f.setSlipRadius(2);
  f.setNextWaypoint(5, 10);
  BOOST_CHECK(f.setNextWaypoint(5, 12) == Status::InTransit);
}

BOOST_AUTO_TEST_CASE(capture_line_modes) {
  auto e = engineFor("0,10:0,20");
  e.setCaptureLine(WaypointEngine::CaptureLine::Absolute);
  e.setPrevPoint(0, 0);
  BOOST_CHECK(e.setNextWaypoint(0, 9.9) == Status::InTransit);   // radii disabled
  BOOST_CHECK(e.setNextWaypoint(40, 10.5) == Status::Advanced);  // past the line, far off
  auto f = engineFor("0,10");
  f.setCaptureLine(WaypointEngine::CaptureLine::On);
  f.setPrevPoint(0, 0);
  BOOST_CHECK(f.setNextWaypoint(0, 8) == Status::Completed);  // radius still counts
}

// Guide §23.6: five points, order = reverse, repeat = 3: starts at (150,-40), four passes.
BOOST_AUTO_TEST_CASE(reverse_order_and_repeats) {
  WaypointEngine e;
  e.setReverse(true);
  e.setRepeat(3);
  e.setSegList(string_to_seglist("60,-40:60,-160:150,-160:180,-100:150,-40"));
  BOOST_CHECK_EQUAL(e.getPoint().x(), 150);
  BOOST_CHECK_EQUAL(e.getPoint().y(), -40);
  int cycled = 0;
  Status s = Status::InTransit;
  for (int visit = 0; visit < 40 && s != Status::Completed; ++visit) {
    const XYPoint p = e.getPoint();
    s = e.setNextWaypoint(p.x(), p.y());
    if (s == Status::Cycled) ++cycled;
  }
  BOOST_CHECK(s == Status::Completed);
  BOOST_CHECK_EQUAL(cycled, 3);
  BOOST_CHECK_EQUAL(e.getCycles(), 4u);
  e.reset();
  BOOST_CHECK_EQUAL(e.getCurrIndex(), 0u);
  BOOST_CHECK_EQUAL(e.getCycles(), 0u);
}

BOOST_AUTO_TEST_CASE(toggle_reverses_each_cycle) {
  WaypointEngine e;
  e.setToggle(true);
  e.setRepeatForever(true);
  e.setSegList(string_to_seglist("0,0:10,0"));
  e.setNextWaypoint(0, 0);
  BOOST_CHECK(e.setNextWaypoint(10, 0) == Status::Cycled);
  BOOST_CHECK_EQUAL(e.getPoint().x(), 10);  // now visiting 10,0 then 0,0
}

BOOST_AUTO_TEST_CASE(empty_list) {
  WaypointEngine e;
  BOOST_CHECK(e.setNextWaypoint(0, 0) == Status::EmptySegList);
}

// Guide §23.8 worked example, and the lead_damper stretch.
BOOST_AUTO_TEST_CASE(track_line_point) {
  const XYPoint prev(0, 0);
  const XYPoint next(100, 0);
  XYPoint p = trackLinePoint(prev, next, 20, -10, 8, -1);
  BOOST_CHECK_CLOSE(p.x(), 28, 1e-9);
  BOOST_CHECK_SMALL(p.y(), 1e-9);
  p = trackLinePoint(prev, next, 95, -3, 8, -1);
  BOOST_CHECK_CLOSE(p.x(), 100, 1e-9);
  p = trackLinePoint(prev, next, 20, -0.5, 8, 1);  // 0.5 m off the line: lead 8 -> 16
  BOOST_CHECK_CLOSE(p.x(), 36, 1e-9);
  p = trackLinePoint(prev, next, 20, -5, 8, 1);  // outside the damper: plain lead
  BOOST_CHECK_CLOSE(p.x(), 28, 1e-9);
}
