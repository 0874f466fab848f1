#include <boost/test/unit_test.hpp>

#include "XYFormatUtils.h"

namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(guide_ang_mag_form) {
  XYVector v = string_to_vector("x=5,y=10,ang=45,mag=20");
  BOOST_TEST(v.valid());
  BOOST_TEST(v.get_spec() == "x=5,y=10,ang=45,mag=20");
  // 20*sin(45) = 14.142; the guide's 12.142 is an arithmetic slip.
  BOOST_TEST(v.xdot() == 14.142136, tt::tolerance(1e-6));
  BOOST_TEST(v.ydot() == 14.142136, tt::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(guide_xdot_ydot_form_serializes_as_ang_mag) {
  XYVector v = string_to_vector("x=5,y=10,xdot=12.142,ydot=12.142");
  BOOST_TEST(v.valid());
  BOOST_TEST(v.ang() == 45.0, tt::tolerance(1e-9));
  BOOST_TEST(v.mag() == 17.171, tt::tolerance(1e-4));
  BOOST_TEST(v.get_spec() == "x=5,y=10,ang=45,mag=17.171");
  XYVector w = string_to_vector("x=5,y=10,xdot=14.142136,ydot=14.142136");
  BOOST_TEST(w.get_spec() == "x=5,y=10,ang=45,mag=20");
}

BOOST_AUTO_TEST_CASE(guide_all_fields) {
  XYVector v = string_to_vector(
      "x=5,y=10,ang=45,mag=20,label=pingu,source=simulator,type=wind,"
      "vertex_size=2,vertex_color=red,edge_color=red,edge_size=2,head_size=12");
  BOOST_TEST(v.valid());
  BOOST_TEST(v.get_label() == "pingu");
  BOOST_TEST(v.get_type() == "wind");
  BOOST_TEST(v.get_head_size() == 12.0);
  BOOST_TEST(string_to_vector(v.get_spec()).get_spec() == v.get_spec());
}

BOOST_AUTO_TEST_CASE(augment_and_scale) {
  XYVector v(0, 0, 90, 1.5);
  v.augment(0, 1.5);
  BOOST_TEST(v.ang() == 45.0, tt::tolerance(1e-9));
  v.scale(-1);  // DRIFT_VECTOR_MULT = -1 reverses
  BOOST_TEST(v.ang() == 225.0, tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(bad_input_is_invalid) {
  for (const char* s : {"", "x=5,y=10", "x=5,ang=4,mag=2", "x=5,y=10,ang=a,mag=3",
                        "x=5,y=10,xdot=1", "x=5,y=10,ang=45,mag=20,nope=1"})
    BOOST_TEST(!string_to_vector(s).valid(), s);
}
