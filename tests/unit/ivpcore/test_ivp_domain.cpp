#include <boost/test/unit_test.hpp>

#include "IvPDomain.h"

BOOST_AUTO_TEST_CASE(variables_in_order_with_extents) {
  IvPDomain d;
  BOOST_CHECK(d.addDomain("course", 0, 359, 360));
  BOOST_CHECK(d.addVar("speed", 0, 3, 16));
  BOOST_CHECK(d.addDomain("depth", 0, 500, 101));
  BOOST_CHECK_EQUAL(d.size(), 3u);
  BOOST_CHECK_EQUAL(d.getDim(), 3u);
  BOOST_CHECK_EQUAL(d.getIndex("speed"), 1);
  BOOST_CHECK_EQUAL(d.getVarIndex("depth"), 2);
  BOOST_CHECK_EQUAL(d.getIndex("heading"), -1);
  BOOST_CHECK_EQUAL(d.getVarName(0), "course");
  BOOST_CHECK_EQUAL(d.getVarName(7), "");
  BOOST_CHECK_CLOSE(d.getVarDelta(1), 0.2, 1e-9);  // speed:0:3:16 steps by 0.2
  BOOST_CHECK_EQUAL(d.getTotalPts(), 581760.0);    // 360 * 16 * 101, as the guide says
  BOOST_CHECK_CLOSE(d.getVal(1, 5), 1.0, 1e-9);
  BOOST_CHECK_EQUAL(d.getVal(1, 15), 3.0);
  BOOST_CHECK_EQUAL(d.getVal(1, 99), 3.0);  // clipped
}

BOOST_AUTO_TEST_CASE(bad_variables_are_refused) {
  IvPDomain d;
  BOOST_CHECK(!d.addDomain("", 0, 1, 2));
  BOOST_CHECK(!d.addDomain("x", 1, 0, 2));
  BOOST_CHECK(!d.addDomain("x", 0, 1, 0));
  BOOST_CHECK(!d.addDomain("x", 0, 1, 1));
  BOOST_CHECK(d.addDomain("x", 2, 2, 1));
  BOOST_CHECK(!d.addDomain("x", 0, 1, 2));  // duplicate
  BOOST_CHECK_EQUAL(d.size(), 1u);
}

BOOST_AUTO_TEST_CASE(native_values_snap_to_points) {
  IvPDomain d;
  d.addDomain("y", -50, 50, 21);
  BOOST_CHECK_EQUAL(d.getDiscreteVal(0, 10), 12u);
  BOOST_CHECK_EQUAL(d.getDiscreteVal(0, 12.4), 12u);
  BOOST_CHECK_EQUAL(d.getDiscreteVal(0, 12.5), 13u);  // halves round up
  BOOST_CHECK_EQUAL(d.getDiscreteVal(0, 11, 0), 12u);
  BOOST_CHECK_EQUAL(d.getDiscreteVal(0, 11, 2), 13u);
  BOOST_CHECK_EQUAL(d.getDiscreteVal(0, -999), 0u);
  BOOST_CHECK_EQUAL(d.getDiscreteVal(0, 999), 20u);
  IvPDomain s;
  s.addDomain("speed", 0, 3, 31);
  BOOST_CHECK_EQUAL(s.getDiscreteVal(0, 0.3, 0), 3u);  // no float shortfall
}

BOOST_AUTO_TEST_CASE(equality_and_optional) {
  IvPDomain a, b;
  a.addDomain("x", 0, 10, 11);
  b.addDomain("x", 0, 10, 11);
  BOOST_CHECK(a == b);
  BOOST_CHECK(b.setVarOptional("x", true));
  BOOST_CHECK(a != b);
  BOOST_CHECK(b.getVarOptional(0));
  BOOST_CHECK(a.sameVar(0, b, 0));
  BOOST_CHECK(!b.setVarOptional("y", true));
}
