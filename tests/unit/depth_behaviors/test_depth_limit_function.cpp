#include <boost/test/unit_test.hpp>
#include <memory>

#include "DepthLimitFunction.h"
#include "IvPTestUtils.h"

using ivptest::at;

namespace {

IvPDomain helmDomain() {
  IvPDomain d;
  d.addDomain("course", 0, 359, 360);
  d.addDomain("depth", 0, 500, 501);
  return d;
}

}  // namespace

// The Delta mission's limit: 7 m with a 1 m tolerance.
BOOST_AUTO_TEST_CASE(full_utility_above_the_limit_none_past_the_tolerance) {
  std::string warnings;
  std::unique_ptr<IvPFunction> f(buildDepthLimitFunction(helmDomain(), 7, 1, warnings));
  BOOST_REQUIRE(f);
  BOOST_CHECK_EQUAL(f->getDim(), 1);
  BOOST_CHECK_EQUAL(f->getVarName(0), "depth");
  BOOST_CHECK_CLOSE(at(f.get(), 0), 100, 0.01);
  BOOST_CHECK_CLOSE(at(f.get(), 7), 100, 1e-9);
  BOOST_CHECK_EQUAL(at(f.get(), 8), 0);
  BOOST_CHECK_EQUAL(at(f.get(), 300), 0);
  // The deepest allowed depth is the best, by a hair: it wins ties with a flat preference,
  // as in the original's Delta run (DESIRED_DEPTH 7).
  BOOST_CHECK_LT(at(f.get(), 0), at(f.get(), 3));
  BOOST_CHECK_LT(at(f.get(), 3), at(f.get(), 7));
}

// PeriodicSurface's ceiling at the surface with no width: 100 at 0 m, nothing deeper.
BOOST_AUTO_TEST_CASE(surface_ceiling_is_a_step) {
  std::string warnings;
  std::unique_ptr<IvPFunction> f(buildDepthLimitFunction(helmDomain(), 0, 0, warnings));
  BOOST_REQUIRE(f);
  BOOST_CHECK_CLOSE(at(f.get(), 0), 100, 1e-9);
  BOOST_CHECK_SMALL(at(f.get(), 1), 1e-9);
  BOOST_CHECK_EQUAL(at(f.get(), 50), 0);
}

BOOST_AUTO_TEST_CASE(default_basewidth_ramps_over_100_m) {
  std::string warnings;
  std::unique_ptr<IvPFunction> f(buildDepthLimitFunction(helmDomain(), 80, 100, warnings));
  BOOST_REQUIRE(f);
  BOOST_CHECK_CLOSE(at(f.get(), 80), 100, 1e-9);
  BOOST_CHECK_CLOSE(at(f.get(), 130), 50, 1e-9);
  BOOST_CHECK_EQUAL(at(f.get(), 180), 0);
  BOOST_CHECK_EQUAL(at(f.get(), 400), 0);
}

BOOST_AUTO_TEST_CASE(no_depth_variable_is_refused) {
  IvPDomain d;
  d.addDomain("speed", 0, 4, 21);
  std::string warnings;
  BOOST_CHECK(buildDepthLimitFunction(d, 7, 1, warnings) == nullptr);
  BOOST_CHECK_EQUAL(warnings, "the helm domain has no depth variable");
}
