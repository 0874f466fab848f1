#include <boost/test/unit_test.hpp>

#include "XYFormatUtils.h"

BOOST_AUTO_TEST_CASE(guide_minimal) {
  XYSeglr s = string_to_seglr("pts={5,5:30,10:90,-20},ray=45");
  BOOST_TEST(s.valid());
  BOOST_TEST(s.size() == 3u);
  BOOST_TEST(s.get_ray_angle() == 45.0);
  BOOST_TEST(s.get_ray_len() == 10.0);  // guide defaults
  BOOST_TEST(s.get_head_size() == 3.0);
  BOOST_TEST(s.get_spec() == "pts={5,5:30,10:90,-20},ray=45");
}

BOOST_AUTO_TEST_CASE(guide_drawing_hints) {
  XYSeglr s = string_to_seglr(
      "pts={5,5:30,10:90,-20},ray=45,ray_len=10,head_size=3,label=alpha,edge_color=red,"
      "edge_size=2,vertex_size=3,vertex_color=green");
  BOOST_TEST(s.valid());
  BOOST_TEST(s.get_label() == "alpha");
  BOOST_TEST(s.get_vertex_color() == "green");
  XYSeglr v = string_to_seglr(
      "pts={5,5:30,10:90,-20},ray=45,ray_len=10,head_size=3,label=alpha,edge_color=red,"
      "edge_size=2,msg=alpha");
  BOOST_TEST(v.get_msg() == "alpha");
  XYSeglr long_ray = string_to_seglr("pts={0,0},ray=90,ray_len=25,head_size=5");
  BOOST_TEST(long_ray.get_spec() == "pts={0,0},ray=90,ray_len=25,head_size=5");
  BOOST_TEST(long_ray.get_ray_base_x() == 25.0);
}

BOOST_AUTO_TEST_CASE(bad_input) {
  for (const char* s : {"", "pts={5,5}", "ray=45", "pts={x},ray=4", "pts={1,1},ray=q"})
    BOOST_TEST(!string_to_seglr(s).valid(), s);
}
