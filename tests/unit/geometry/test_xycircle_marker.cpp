#include <boost/test/unit_test.hpp>

#include "XYFormatUtils.h"

BOOST_AUTO_TEST_CASE(circle_round_trip_and_queries) {
  XYCircle c = string_to_circle("x=10,y=-5,radius=20,edge_color=gray70,label=alert");
  BOOST_TEST(c.valid());
  BOOST_TEST(c.get_spec() == "x=10,y=-5,radius=20,label=alert,edge_color=gray70");
  BOOST_TEST(c.contains(20, -5));
  BOOST_TEST(!c.contains(40, -5));
  BOOST_TEST(c.dist_to(40, -5) == 10.0);
  BOOST_TEST(c.seg_intercepts(-100, 0, 100, 0));
  BOOST_TEST(!string_to_circle("x=1,y=2").valid());
  BOOST_TEST(!string_to_circle("x=1,y=2,radius=-3").valid());
}

BOOST_AUTO_TEST_CASE(guide_markers) {
  XYMarker a = string_to_marker("type=efield,x=100,y=20,scale=4.3,label=alpha,color=red,width=4.5");
  BOOST_TEST(a.valid());
  BOOST_TEST(a.get_type() == "efield");
  BOOST_TEST(a.get_vx() == 100.0);
  BOOST_TEST(a.get_scale() == 4.3);
  BOOST_TEST(a.get_width() == 4.5);
  BOOST_TEST(a.get_color() == "red");
  BOOST_TEST(a.get_label() == "alpha");
  BOOST_TEST(a.get_spec() == "type=efield,x=100,y=20,width=4.5,scale=4.3,color=red,label=alpha");
  XYMarker b = string_to_marker("type=square,lat=42.358,lon=-71.0874,scale=2,color=blue,width=8");
  BOOST_TEST(b.valid());
  BOOST_TEST(b.has_latlon());
  BOOST_TEST(b.get_lon() == -71.0874);
  BOOST_TEST(string_to_marker(b.get_spec()).get_spec() == b.get_spec());
  BOOST_TEST(!string_to_marker("x=1,y=2").valid());
  BOOST_TEST(!string_to_marker("type=square").valid());
}
