#include <boost/test/unit_test.hpp>

#include "ExternalDrift.h"
#include "Wormhole.h"

namespace tt = boost::test_tools;

BOOST_AUTO_TEST_CASE(vector_forms) {
  ExternalDrift d;
  BOOST_TEST(d.setVectorFromString("90, 1.5"));
  BOOST_TEST(d.x() == 1.5, tt::tolerance(1e-9));
  BOOST_CHECK_SMALL(d.y(), 1e-9);
  BOOST_TEST(d.summary() == "ang=90, mag=1.5, xmag=1.5, ymag=0");
  d.multiply(2);
  BOOST_TEST(d.mag() == 3.0, tt::tolerance(1e-9));
  d.multiply(-1);
  BOOST_TEST(d.ang() == 270.0, tt::tolerance(1e-9));
  BOOST_TEST(!d.setVectorFromString("east, 3"));
  BOOST_TEST(d.mag() == 3.0, tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(gust_script_nets_zero) {
  ExternalDrift d;
  d.setX(0.3);
  d.setY(-0.2);
  BOOST_TEST(d.addVectorFromString("137, 0.25"));
  for (int i = 0; i < 5; ++i) BOOST_TEST(d.addVectorFromString("137, -0.25"));
  for (int i = 0; i < 4; ++i) d.addVector(137, 0.25);
  BOOST_TEST(d.x() == 0.3, tt::tolerance(1e-9));
  BOOST_TEST(d.y() == -0.2, tt::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(wormhole_moves_on_entry_only) {
  Wormhole w("one");
  std::string why;
  BOOST_TEST(w.setParam("madrid_poly",
                        "format=ellipse,x=80,y=-180,degs=0,major=160,minor=20,pts=20", why));
  BOOST_TEST(
      w.setParam("weber_poly", "format=ellipse,x=80,y=0,degs=0,major=160,minor=20,pts=20", why));
  BOOST_TEST(w.setParam("connection", "from_madrid", why));
  BOOST_TEST(!w.setParam("connection", "both", why));
  BOOST_TEST(!w.setParam("madrid_poly", "junk", why));
  double x = 80, y = -200;
  BOOST_TEST(!w.apply(x, y));
  y = -182;
  BOOST_TEST(w.apply(x, y));
  BOOST_TEST(y == -2.0, tt::tolerance(1e-6));
  BOOST_TEST(!w.apply(x, y));
}
