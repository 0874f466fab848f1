#include <boost/test/unit_test.hpp>
#include <memory>

#include "OneVarFunction.h"

BOOST_AUTO_TEST_CASE(runs_on_a_line_merge) {
  IvPDomain d;
  d.addDomain("x", 0, 9, 10);
  std::vector<double> v = {0, 1, 2, 3, 3, 3, 3, 1, -1, 7};
  std::unique_ptr<IvPFunction> f(buildOneVarFunction(d, v));
  BOOST_REQUIRE(f);
  std::string why;
  BOOST_CHECK(f->getPDMap()->checkCoverage(why));
  for (int i = 0; i < 10; ++i) {
    double got = 0;
    BOOST_REQUIRE(f->evalIndexPoint({i}, got));
    BOOST_CHECK_CLOSE(got + 10, v[i] + 10, 1e-9);
  }
  BOOST_CHECK_EQUAL(f->size(), 4);  // [0,3] [4,6] [7,8] [9]
}

BOOST_AUTO_TEST_CASE(bad_input) {
  IvPDomain d;
  d.addDomain("x", 0, 9, 10);
  BOOST_CHECK(buildOneVarFunction(d, {1, 2}) == nullptr);
  IvPDomain two = d;
  two.addDomain("y", 0, 1, 2);
  BOOST_CHECK(buildOneVarFunction(two, std::vector<double>(10, 0)) == nullptr);
  IvPDomain one;
  one.addDomain("z", 5, 5, 1);
  std::unique_ptr<IvPFunction> f(buildOneVarFunction(one, {4}));
  BOOST_REQUIRE(f);
  BOOST_CHECK_EQUAL(f->size(), 1);
}
