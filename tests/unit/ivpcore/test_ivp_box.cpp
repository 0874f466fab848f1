#include <boost/test/unit_test.hpp>

#include "IvPBox.h"

BOOST_AUTO_TEST_CASE(bounds_and_interior_function) {
  IvPBox b(2);
  b.setPTS(0, 2, 5);
  b.setPTS(1, 10, 10);
  b.setWT(0, 1.5);
  b.setWT(1, -2);
  b.setWT(2, 7);
  BOOST_CHECK_EQUAL(b.getDim(), 2);
  BOOST_CHECK_EQUAL(b.extent(0), 4);
  BOOST_CHECK_EQUAL(b.volume(), 4);
  BOOST_CHECK(!b.isPoint());
  int p[2] = {3, 10};
  BOOST_CHECK(b.contains(p));
  BOOST_CHECK_CLOSE(b.ptVal(p), 1.5 * 3 - 20 + 7, 1e-12);
  BOOST_CHECK_CLOSE(b.maxVal(), 1.5 * 5 - 20 + 7, 1e-12);
  BOOST_CHECK_CLOSE(b.minVal(), 1.5 * 2 - 20 + 7, 1e-12);
  BOOST_CHECK(b.maxPoint() == std::vector<int>({5, 10}));
}

BOOST_AUTO_TEST_CASE(intersection) {
  IvPBox a(2), b(2), c(2);
  a.setPTS(0, 0, 10);
  a.setPTS(1, 0, 10);
  b.setPTS(0, 5, 20);
  b.setPTS(1, 8, 9);
  c.setPTS(0, 11, 12);
  c.setPTS(1, 0, 10);
  BOOST_CHECK(a.intersects(b));
  BOOST_CHECK(!a.intersects(c));
  IvPBox k = a;
  BOOST_CHECK(!k.intersect(c));
  BOOST_CHECK(k == a);
  BOOST_CHECK(k.intersect(b));
  BOOST_CHECK_EQUAL(k.pt(0, 0), 5);
  BOOST_CHECK_EQUAL(k.pt(0, 1), 10);
  BOOST_CHECK_EQUAL(k.pt(1, 0), 8);
  BOOST_CHECK_EQUAL(k.pt(1, 1), 9);
  IvPBox other(3);
  BOOST_CHECK(!a.intersects(other));
}

BOOST_AUTO_TEST_CASE(flat_function_ties_go_low) {
  IvPBox b(1);
  b.setPTS(0, 3, 9);
  b.setWT(1, 4);
  BOOST_CHECK(b.maxPoint() == std::vector<int>({3}));
  BOOST_CHECK_EQUAL(b.maxVal(), 4);
}
