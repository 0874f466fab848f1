#include <boost/test/unit_test.hpp>
#include <cmath>

#include "AOF_Gaussian.h"
#include "AOF_Linear.h"

namespace {

IvPDomain xy() {
  IvPDomain d;
  d.addDomain("x", -250, 250, 501);
  d.addDomain("y", -250, 250, 501);
  return d;
}

}  // namespace

BOOST_AUTO_TEST_CASE(gaussian) {
  AOF_Gaussian aof(xy());
  BOOST_CHECK_CLOSE(aof.evalPoint({0, 0}), 100, 1e-9);  // defaults: centre 0,0, range 100
  BOOST_CHECK(aof.setParam("xcent", 50));
  BOOST_CHECK(aof.setParam("ycent", -150));
  BOOST_CHECK(aof.setParam("sigma", 32.4));
  BOOST_CHECK(aof.setParam("range", 150));
  BOOST_CHECK(!aof.setParam("foo", 1));
  BOOST_CHECK(!aof.setParam("xcent", std::string("1")));
  BOOST_CHECK(aof.initialize());
  BOOST_CHECK_CLOSE(aof.evalPoint({50, -150}), 150, 1e-9);
  BOOST_CHECK_CLOSE(aof.evalPoint({82.4, -150}), 150 * std::exp(-0.5), 1e-9);   // 90.98
  BOOST_CHECK_CLOSE(aof.evalPoint({114.8, -150}), 150 * std::exp(-2.0), 1e-9);  // 20.30
}

BOOST_AUTO_TEST_CASE(linear_and_extract) {
  AOF_Linear aof(xy());
  BOOST_CHECK(aof.setParam("mcoeff", 2));
  BOOST_CHECK(aof.setParam("ncoeff", -1));
  BOOST_CHECK(aof.setParam("bscalar", 7));
  BOOST_CHECK(!aof.setParam("m_coeff", 2));
  BOOST_CHECK_CLOSE(aof.evalPoint({3, 4}), 2 * 3 - 4 + 7, 1e-12);
  BOOST_CHECK_EQUAL(aof.extract("y", {3, 4}), 4);
  BOOST_CHECK_EQUAL(aof.extract("z", {3, 4}), 0);
  BOOST_CHECK(aof.getDomain() == xy());
}
