#include <boost/test/unit_test.hpp>
#include <memory>

#include "IvPTestUtils.h"
#include "ZAIC_Vector.h"

using ivptest::at;

// Listing 10.4's ten pairs over depth [0,600]; the last pair (999) lies outside.
BOOST_AUTO_TEST_CASE(listing_10_4) {
  IvPDomain domain;
  domain.addVar("depth", 0, 600, 601);
  ZAIC_Vector zaic_vector(domain, "depth");
  std::vector<double> domain_vals = {100, 150, 180, 220, 360, 419, 480, 520, 560, 999};
  std::vector<double> range_vals = {80, 15, 35, 40, 55, 95, 75, 65, 85, 34};
  zaic_vector.setDomainVals(domain_vals);
  zaic_vector.setRangeVals(range_vals);
  BOOST_REQUIRE(zaic_vector.stateOK());
  std::unique_ptr<IvPFunction> f(zaic_vector.extractIvPFunction());
  BOOST_REQUIRE(f);
  for (size_t i = 0; i + 1 < domain_vals.size(); ++i)
    BOOST_CHECK_CLOSE(at(f.get(), domain_vals[i]), range_vals[i], 1e-9);
  BOOST_CHECK_CLOSE(at(f.get(), 0), 80, 1e-9);
  BOOST_CHECK_CLOSE(at(f.get(), 125), 47.5, 1e-9);
  BOOST_CHECK_CLOSE(at(f.get(), 600), 85 + (34.0 - 85) * 40 / 439, 1e-9);
  BOOST_CHECK_EQUAL(f->size(), 10);  // a flat start, then one piece per pair of pairs
}

BOOST_AUTO_TEST_CASE(unsorted_pairs_are_sorted) {
  IvPDomain d;
  d.addVar("x", 0, 10, 11);
  ZAIC_Vector z(d, "x");
  z.setDomainVals({10, 0});
  z.setRangeVals({0, 100});
  std::unique_ptr<IvPFunction> f(z.extractIvPFunction());
  BOOST_REQUIRE(f);
  BOOST_CHECK_CLOSE(at(f.get(), 3), 70, 1e-9);
  BOOST_CHECK_EQUAL(f->size(), 1);
}

BOOST_AUTO_TEST_CASE(bad_input_is_fatal) {
  IvPDomain d;
  d.addVar("x", 0, 10, 11);
  ZAIC_Vector unequal(d, "x");
  unequal.setDomainVals({1, 2});
  unequal.setRangeVals({1});
  BOOST_CHECK(unequal.extractIvPFunction() == nullptr);
  BOOST_CHECK(!unequal.stateOK());
  BOOST_CHECK(!unequal.getWarnings().empty());
  ZAIC_Vector empty(d, "x");
  BOOST_CHECK(empty.extractIvPFunction() == nullptr);
  ZAIC_Vector dup(d, "x");
  dup.setDomainVals({1, 1});
  dup.setRangeVals({1, 2});
  BOOST_CHECK(dup.extractIvPFunction() == nullptr);
  ZAIC_Vector nan(d, "x");
  nan.setDomainVals({1, std::nan("")});
  nan.setRangeVals({1, 2});
  BOOST_CHECK(nan.extractIvPFunction() == nullptr);
  ZAIC_Vector novar(d, "y");
  BOOST_CHECK(!novar.stateOK());
}
