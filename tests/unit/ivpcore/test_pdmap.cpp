#include <boost/test/unit_test.hpp>

#include "PDMap.h"

namespace {

PDMap twoPieces() {
  IvPDomain d;
  d.addDomain("x", 0, 9, 10);
  PDMap m(d);
  IvPBox a(1), b(1);
  a.setPTS(0, 0, 4);
  a.setWT(0, 2);
  b.setPTS(0, 5, 9);
  b.setWT(1, 3);
  m.addBox(a);
  m.addBox(b);
  return m;
}

}  // namespace

BOOST_AUTO_TEST_CASE(evaluation_with_and_without_index) {
  PDMap m = twoPieces();
  double v = 0;
  BOOST_CHECK(m.evalPoint({4}, v));
  BOOST_CHECK_EQUAL(v, 8);
  BOOST_CHECK(!m.evalPoint({10}, v));
  BOOST_CHECK(!m.evalPoint({1, 1}, v));
  BOOST_CHECK(m.getIndex() == nullptr);
  m.updateGrid();
  BOOST_REQUIRE(m.getIndex() != nullptr);
  BOOST_CHECK(m.evalPoint({7}, v));
  BOOST_CHECK_EQUAL(v, 3);
  BOOST_CHECK_EQUAL(m.getMaxWT(), 8);
  BOOST_CHECK_EQUAL(m.getMinWT(), 0);
  PDMap copy = m;
  BOOST_CHECK(copy.getIndex() != nullptr);
  BOOST_CHECK_EQUAL(copy.bx(1).wt(1), 3);  // reading keeps the index
  BOOST_CHECK(copy.getIndex() != nullptr);
  copy.editBox(0).setWT(1, 1);  // editing drops the index
  BOOST_CHECK(copy.getIndex() == nullptr);
}

BOOST_AUTO_TEST_CASE(coverage_check) {
  PDMap m = twoPieces();
  std::string why;
  BOOST_CHECK(m.checkCoverage(why));
  IvPBox extra(1);
  extra.setPTS(0, 4, 5);
  PDMap twice = m;
  twice.addBox(extra);
  BOOST_CHECK(!twice.checkCoverage(why));
  BOOST_CHECK(why.find("twice") != std::string::npos);
  PDMap gap(m.getDomain());
  gap.addBox(m.bx(0));
  BOOST_CHECK(!gap.checkCoverage(why));
  BOOST_CHECK(why.find("not covered") != std::string::npos);
  PDMap outside(m.getDomain());
  outside.addBox(extra);
  outside.editBox(0).setPTS(0, 8, 12);
  BOOST_CHECK(!outside.checkBounds(why));
  PDMap wrongdim(m.getDomain());
  wrongdim.addBox(IvPBox(2));
  BOOST_CHECK(!wrongdim.checkBounds(why));
  PDMap nodomain{IvPDomain()};
  BOOST_CHECK(!nodomain.checkBounds(why));
}
