// XYCommsPulse, the VIEW_COMMS_PULSE object (users guide 46.8.5, 95.5).
#include <boost/test/unit_test.hpp>

#include "XYCommsPulse.h"

// The guide's construction example (46.8.5) and its string.
BOOST_AUTO_TEST_CASE(the_guides_example_pulse) {
  XYCommsPulse p(91, 29, 6.7, 1.4);
  p.set_label("GILDA2HENRY_MSG");
  p.set_duration(10);
  p.set_beam_width(7);
  p.set_fill(0.35);
  p.set_color("fill", "white");
  p.set_time(1350201497.27);
  BOOST_TEST(p.get_spec() ==
             "sx=91,sy=29,tx=6.7,ty=1.4,beam_width=7,duration=10,fill=0.35,"
             "label=GILDA2HENRY_MSG,fill_color=white,time=1350201497.27");
}

BOOST_AUTO_TEST_CASE(the_guides_report_pulse_string_round_trips) {
  const std::string spec =
      "sx=109.63,sy=-60.06,tx=30.96,ty=-60.22,beam_width=7,duration=10,fill=0.35,"
      "label=JAMES2IKE,edge_color=green,fill_color=red,time=2652414456.59,edge_size=1";
  auto p = stringToCommsPulse(spec);
  BOOST_REQUIRE(p);
  BOOST_TEST(p->get_edge_color() == "green");
  BOOST_TEST(p->get_spec() == spec);
}

BOOST_AUTO_TEST_CASE(bad_pulse_strings_are_refused) {
  BOOST_TEST(!stringToCommsPulse("sx=1,sy=2,tx=3"));
  BOOST_TEST(!stringToCommsPulse("sx=1,sy=2,tx=3,ty=4,colour=red"));
  BOOST_TEST(!stringToCommsPulse("sx=a,sy=2,tx=3,ty=4"));
  const XYCommsPulse d;
  BOOST_TEST(d.get_duration() == 3.0);  // the viewer's default lifetime
}
