#include <boost/test/unit_test.hpp>
#include <memory>

#include "IvPFunction.h"

BOOST_AUTO_TEST_CASE(weight_context_and_evaluation) {
  IvPDomain d;
  d.addDomain("speed", 0, 4, 41);
  auto* map = new PDMap(d);
  IvPBox b(1);
  b.setPTS(0, 0, 40);
  b.setWT(0, 1);  // value = speed index
  map->addBox(b);
  map->updateGrid();
  std::unique_ptr<IvPFunction> f(new IvPFunction(map));
  f->setPWT(100);
  f->setContextStr("waypt_survey");
  BOOST_CHECK_EQUAL(f->getPWT(), 100);
  BOOST_CHECK_EQUAL(f->getContextStr(), "waypt_survey");
  BOOST_CHECK_EQUAL(f->getDim(), 1);
  BOOST_CHECK_EQUAL(f->size(), 1);
  BOOST_CHECK_EQUAL(f->getVarName(0), "speed");
  double v = 0;
  BOOST_CHECK(f->evalPoint({2.0}, v));
  BOOST_CHECK_EQUAL(v, 20);
  BOOST_CHECK(f->evalPoint({2.04}, v));  // snaps to the nearest point
  BOOST_CHECK_EQUAL(v, 20);
  BOOST_CHECK(f->evalIndexPoint({7}, v));
  BOOST_CHECK_EQUAL(v, 7);
  BOOST_CHECK(!f->evalPoint({1, 2}, v));
  std::unique_ptr<IvPFunction> c(f->copy());
  BOOST_CHECK_EQUAL(c->getPWT(), 100);
  BOOST_CHECK_EQUAL(c->getContextStr(), "waypt_survey");
  BOOST_CHECK(c->getPDMap() != f->getPDMap());
  BOOST_CHECK(c->getPDMap()->getIndex() != nullptr);
  std::unique_ptr<IvPFunction> empty(new IvPFunction(nullptr));
  BOOST_CHECK_EQUAL(empty->size(), 0);
  BOOST_CHECK(!empty->evalIndexPoint({0}, v));
}
