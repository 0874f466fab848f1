#include <boost/test/unit_test.hpp>
#include <memory>

#include "IvPTestUtils.h"
#include "ZAIC_LEQ.h"

using ivptest::at;

namespace {

IvPDomain depth() {
  IvPDomain d;
  d.addVar("depth", 0, 600, 601);
  return d;
}

}  // namespace

// Figure 29 / Listing 10.3: summit 150, utilities 20..120, basewidth 60, three pieces with
// the descending ramp of the worked formula (4).
BOOST_AUTO_TEST_CASE(figure_29) {
  ZAIC_LEQ zaic_leq(depth(), "depth");
  zaic_leq.setSummit(150);
  zaic_leq.setMinMaxUtil(20, 120);
  zaic_leq.setBaseWidth(60);
  BOOST_REQUIRE(zaic_leq.stateOK());
  std::unique_ptr<IvPFunction> f(zaic_leq.extractIvPFunction());
  BOOST_REQUIRE(f);
  BOOST_CHECK_EQUAL(f->size(), 3);
  BOOST_CHECK_CLOSE(at(f.get(), 0), 120, 1e-9);
  BOOST_CHECK_CLOSE(at(f.get(), 150), 120, 1e-9);
  BOOST_CHECK_CLOSE(at(f.get(), 180), 70, 1e-9);
  BOOST_CHECK_CLOSE(at(f.get(), 200), 20 + 100 * 10.0 / 60, 1e-9);  // 36.667
  BOOST_CHECK_CLOSE(at(f.get(), 210), 20, 1e-9);
  BOOST_CHECK_CLOSE(at(f.get(), 211), 20, 1e-9);
  BOOST_CHECK_CLOSE(at(f.get(), 600), 20, 1e-9);
}

BOOST_AUTO_TEST_CASE(step_without_basewidth) {
  ZAIC_LEQ z(depth(), "depth");
  z.setSummit(150);
  std::unique_ptr<IvPFunction> f(z.extractIvPFunction());
  BOOST_REQUIRE(f);
  BOOST_CHECK_EQUAL(f->size(), 2);
  BOOST_CHECK_EQUAL(at(f.get(), 150), 100);
  BOOST_CHECK_EQUAL(at(f.get(), 151), 0);
}

BOOST_AUTO_TEST_CASE(setter_rules) {
  ZAIC_LEQ z(depth(), "depth");
  BOOST_CHECK(z.setSummit(650));
  BOOST_CHECK_EQUAL(z.getSummit(), 600);
  BOOST_CHECK(!z.getWarnings().empty());
  BOOST_CHECK(z.stateOK());
  BOOST_CHECK(!z.setBaseWidth(-1));
  BOOST_CHECK(!z.stateOK());
  BOOST_CHECK(z.extractIvPFunction() == nullptr);

  ZAIC_LEQ m(depth(), "depth");
  BOOST_CHECK(!m.setMinMaxUtil(120, 20));
  BOOST_CHECK(!m.stateOK());

  ZAIC_LEQ v(depth(), "speed");
  BOOST_CHECK(!v.stateOK());
  BOOST_CHECK(v.extractIvPFunction() == nullptr);
}
