#include <boost/test/unit_test.hpp>
#include <memory>

#include "OF_Coupler.h"
#include "ZAIC_PEAK.h"

namespace {

IvPDomain helm() {
  IvPDomain d;
  d.addDomain("course", 0, 359, 360);
  d.addDomain("speed", 0, 4, 21);
  return d;
}

IvPFunction* speedFn() {
  ZAIC_PEAK z(helm(), "speed");
  z.setSummit(2.0);
  z.setPeakWidth(0.5);
  z.setBaseWidth(1.0);
  z.setSummitDelta(0.8);
  return z.extractIvPFunction();
}

IvPFunction* courseFn() {
  ZAIC_PEAK z(helm(), "course");
  z.setSummit(135);
  z.setBaseWidth(180);
  z.setSummitDelta(0);
  z.setValueWrap(true);
  return z.extractIvPFunction();
}

void range(const IvPFunction* f, double& lo, double& hi) {
  lo = 1e300;
  hi = -1e300;
  const IvPDomain& d = f->getDomain();
  for (unsigned int i = 0; i < d.getVarPoints(0); ++i)
    for (unsigned int j = 0; j < d.getVarPoints(1); ++j) {
      double v = 0;
      BOOST_REQUIRE(f->evalIndexPoint({static_cast<int>(i), static_cast<int>(j)}, v));
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
}

}  // namespace

// Listing 13.6: the SimpleWaypoint's two ZAIC functions coupled 50/50.
BOOST_AUTO_TEST_CASE(simple_waypoint_coupling) {
  IvPFunction* crs_ipf = courseFn();
  IvPFunction* spd_ipf = speedFn();
  const int pieces = crs_ipf->size() * spd_ipf->size();
  OF_Coupler coupler;
  std::unique_ptr<IvPFunction> ivp_function(coupler.couple(crs_ipf, spd_ipf, 50, 50));
  BOOST_REQUIRE(ivp_function);
  BOOST_CHECK_EQUAL(ivp_function->size(), pieces);
  BOOST_CHECK_EQUAL(ivp_function->getDim(), 2);
  BOOST_CHECK_EQUAL(ivp_function->getVarName(0), "course");
  std::string why;
  BOOST_CHECK(ivp_function->getPDMap()->checkCoverage(why));
  double lo = 0, hi = 0;
  range(ivp_function.get(), lo, hi);
  BOOST_CHECK_SMALL(lo, 1e-9);
  BOOST_CHECK_CLOSE(hi, 100, 1e-9);
  double v = 0;
  BOOST_REQUIRE(ivp_function->evalPoint({135, 2.0}, v));
  BOOST_CHECK_CLOSE(v, 100, 1e-9);
}

BOOST_AUTO_TEST_CASE(weights_and_normalisation) {
  // Unnormalised: exactly wa*a + wb*b.
  OF_Coupler raw;
  raw.disableNormalize();
  std::unique_ptr<IvPFunction> g(raw.couple(courseFn(), speedFn(), 75, 25));
  std::unique_ptr<IvPFunction> a(courseFn()), b(speedFn());
  for (double c : {0.0, 100.0, 135.0, 300.0})
    for (double s : {0.0, 1.4, 2.0, 3.8}) {
      double gv = 0, av = 0, bv = 0;
      BOOST_REQUIRE(g->evalPoint({c, s}, gv));
      a->evalPoint({c}, av);
      b->evalPoint({s}, bv);
      BOOST_CHECK_CLOSE(gv + 1, 75 * av + 25 * bv + 1, 1e-9);
    }
  OF_Coupler other;
  BOOST_CHECK(other.setNormalRange(-10, 10));
  BOOST_CHECK(!other.setNormalRange(5, 5));
  std::unique_ptr<IvPFunction> h(other.couple(courseFn(), speedFn(), 1, 1));
  double lo = 0, hi = 0;
  range(h.get(), lo, hi);
  BOOST_CHECK_CLOSE(lo, -10, 1e-9);
  BOOST_CHECK_CLOSE(hi, 10, 1e-9);
}

BOOST_AUTO_TEST_CASE(bad_inputs) {
  OF_Coupler coupler;
  BOOST_CHECK(coupler.couple(nullptr, speedFn()) == nullptr);
  BOOST_CHECK(coupler.couple(speedFn(), speedFn()) == nullptr);  // both over speed
  BOOST_CHECK(!coupler.getWarnings().empty());
}
