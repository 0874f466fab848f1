#include <boost/test/unit_test.hpp>
#include <memory>

#include "IvPTestUtils.h"
#include "ZAIC_HEQ.h"

using ivptest::at;

// Figure 30: the Figure 29 parameters read as "greater than or equal".
BOOST_AUTO_TEST_CASE(figure_30) {
  IvPDomain d;
  d.addVar("depth", 0, 600, 601);
  ZAIC_HEQ z(d, "depth");
  z.setSummit(150);
  z.setMinMaxUtil(20, 120);
  z.setBaseWidth(60);
  std::unique_ptr<IvPFunction> f(z.extractIvPFunction());
  BOOST_REQUIRE(f);
  BOOST_CHECK_EQUAL(f->size(), 3);
  BOOST_CHECK_CLOSE(at(f.get(), 150), 120, 1e-9);
  BOOST_CHECK_CLOSE(at(f.get(), 600), 120, 1e-9);
  BOOST_CHECK_CLOSE(at(f.get(), 120), 70, 1e-9);
  BOOST_CHECK_CLOSE(at(f.get(), 90), 20, 1e-9);
  BOOST_CHECK_CLOSE(at(f.get(), 0), 20, 1e-9);
}

BOOST_AUTO_TEST_CASE(setter_rules) {
  IvPDomain d;
  d.addVar("depth", 0, 600, 601);
  ZAIC_HEQ z(d, "depth");
  BOOST_CHECK(z.setSummit(-5));
  BOOST_CHECK_EQUAL(z.getSummit(), 0);
  BOOST_CHECK(z.stateOK());
  std::unique_ptr<IvPFunction> f(z.extractIvPFunction());
  BOOST_REQUIRE(f);
  BOOST_CHECK_EQUAL(f->size(), 1);  // everything is >= 0
  BOOST_CHECK(!z.setMinMaxUtil(1, 1));
  BOOST_CHECK(z.extractIvPFunction() == nullptr);
}
