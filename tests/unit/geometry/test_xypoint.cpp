#include <boost/test/unit_test.hpp>

#include "XYFormatUtils.h"

BOOST_AUTO_TEST_CASE(guide_standard_forms) {
  XYPoint a = string_to_point("x=60, y=-40");
  BOOST_TEST(a.valid());
  BOOST_TEST(a.x() == 60.0);
  BOOST_TEST(a.y() == -40.0);
  BOOST_TEST(a.z() == 0.0);
  XYPoint b = string_to_point("x=60, y=-40, z=12");
  BOOST_TEST(b.z() == 12.0);
  XYPoint c = string_to_point("z=19, y=5, x=23");
  BOOST_TEST(c.x() == 23.0);
  BOOST_TEST(c.y() == 5.0);
  BOOST_TEST(c.z() == 19.0);
}

BOOST_AUTO_TEST_CASE(guide_simplified_forms) {
  XYPoint a = string_to_point("60,-40");
  BOOST_TEST(a.valid());
  BOOST_TEST(a.x() == 60.0);
  BOOST_TEST(a.y() == -40.0);
  XYPoint b = string_to_point("60, -40, 0");
  BOOST_TEST(b.valid());
  BOOST_TEST(b.z() == 0.0);
}

BOOST_AUTO_TEST_CASE(guide_all_optional_fields) {
  XYPoint p = string_to_point(
      "x=60, y=-40, label=home, label_color=red, source=henry, type=waypoint, "
      "time=30, active=false, vertex_color=white, vertex_size=5, msg=bingo");
  BOOST_TEST(p.valid());
  BOOST_TEST(p.get_label() == "home");
  BOOST_TEST(p.get_label_color() == "red");
  BOOST_TEST(p.get_source() == "henry");
  BOOST_TEST(p.get_type() == "waypoint");
  BOOST_TEST(p.get_time() == 30.0);
  BOOST_TEST(!p.active());
  BOOST_TEST(p.get_vertex_color() == "white");
  BOOST_TEST(p.get_vertex_size() == 5.0);
  BOOST_TEST(p.get_msg() == "bingo");
  // One serialization format, and it parses back to the same thing.
  const std::string spec = p.get_spec();
  BOOST_TEST(spec ==
             "x=60,y=-40,label=home,label_color=red,msg=bingo,type=waypoint,source=henry,"
             "time=30,active=false,vertex_color=white,vertex_size=5");
  BOOST_TEST(string_to_point(spec).get_spec() == spec);
}

BOOST_AUTO_TEST_CASE(guide_viewer_example_matches_class_serialization) {
  // Guide 46.8.3: the recommended XYPoint(5,25) + label + vertex size.
  XYPoint pt(5, 25);
  pt.set_label("home");
  pt.set_vertex_size(3);
  BOOST_TEST(pt.get_spec() == "x=5,y=25,label=home,vertex_size=3");
  BOOST_TEST(string_to_point("x=5,y=25,label=home,vertex_size=3").get_spec() == pt.get_spec());
}

BOOST_AUTO_TEST_CASE(bad_input_is_invalid_not_fatal) {
  for (const char* s : {"", "x=1", "y=2", "x=a,y=2", "1", "1,2,3,4", "x=1,y=2,bogus=3",
                        "x=1,y=2,vertex_size=-1", "{{{", ",,,", "x==,y=="})
    BOOST_TEST(!string_to_point(s).valid(), s);
}

BOOST_AUTO_TEST_CASE(get_spec_with_extra_params) {
  // Guide Listing 13.4: the SimpleWaypoint behavior posts its point with get_spec("active=..").
  XYPoint p(60, -40);
  p.set_label("alder's next waypoint");
  p.set_type("waypoint");
  p.set_source("transit");
  BOOST_TEST(p.get_spec("active=true") ==
             "x=60,y=-40,label=alder's next waypoint,type=waypoint,source=transit");
  BOOST_TEST(p.get_spec("active=false") ==
             "x=60,y=-40,label=alder's next waypoint,type=waypoint,source=transit,active=false");
  BOOST_TEST(p.active());  // the point itself is untouched
  BOOST_TEST(p.get_spec("label=b, foo=3") == "x=60,y=-40,label=b,type=waypoint,source=transit,foo=3");
  BOOST_TEST(p.get_spec(3) == "x=60,y=-40,label=alder's next waypoint,type=waypoint,source=transit");
  BOOST_TEST(p.get_spec() == p.get_spec(std::string()));
}
