// gen_obstacles' algorithm: octagons inside a convex region, apart by min_range.
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "ObstacleGenerator.h"
#include "ObstacleGeometry.h"
#include "XYFormatUtils.h"

namespace {
ObstacleGenSpec boAlphaSpec() {
  ObstacleGenSpec s;
  s.region = string_to_poly("pts={30,-20:30,-140:120,-140:120,-20}");
  s.amount = 5;
  s.min_size = 1;
  s.max_size = 6;
  s.min_range = 20;
  s.snap = 1;
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(obstacles_lie_in_the_region_and_keep_their_distance) {
  for (unsigned int seed = 1; seed <= 20; ++seed) {
    std::mt19937 rng(seed);
    const ObstacleGenSpec spec = boAlphaSpec();
    const auto obs = generateObstacles(spec, rng);
    BOOST_TEST_CONTEXT("seed " << seed) {
      BOOST_TEST(obs.size() == 5u);
      for (size_t i = 0; i < obs.size(); ++i) {
        BOOST_TEST(obs[i].label() == "ob_" + std::to_string(i));
        BOOST_TEST(obs[i].poly.size() == 8u);
        BOOST_TEST(obs[i].poly.is_convex());
        BOOST_TEST(spec.region.contains(obs[i].poly));
        for (unsigned int k = 0; k < 8; ++k) {
          // --meter: whole metres.
          BOOST_TEST(obs[i].poly.get_vx(k) == std::round(obs[i].poly.get_vx(k)));
        }
        for (size_t j = 0; j < i; ++j) BOOST_TEST(polygonDistance(obs[i].poly, obs[j].poly) >= 20);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(the_size_is_the_octagons_radius) {
  ObstacleGenSpec spec = boAlphaSpec();
  spec.min_size = spec.max_size = 5;
  spec.snap = 0;
  std::mt19937 rng(7);
  for (const ObstacleSpec& o : generateObstacles(spec, rng)) {
    const double cx = o.poly.get_centroid_x(), cy = o.poly.get_centroid_y();
    for (unsigned int k = 0; k < 8; ++k)
      BOOST_TEST(std::hypot(o.poly.get_vx(k) - cx, o.poly.get_vy(k) - cy) == 5.0,
                 boost::test_tools::tolerance(1e-9));
  }
}

BOOST_AUTO_TEST_CASE(a_full_region_gives_as_many_as_fit_and_a_seed_repeats) {
  ObstacleGenSpec spec = boAlphaSpec();
  spec.amount = 200;
  std::mt19937 a(3), b(3);
  const auto first = generateObstacles(spec, a);
  const auto again = generateObstacles(spec, b);
  BOOST_TEST(first.size() < 200u);
  BOOST_TEST(first.size() >= 5u);
  BOOST_REQUIRE(first.size() == again.size());
  for (size_t i = 0; i < first.size(); ++i) BOOST_TEST(first[i].spec() == again[i].spec());
}

BOOST_AUTO_TEST_CASE(unworkable_specs_are_named) {
  ObstacleGenSpec spec = boAlphaSpec();
  spec.max_size = 0.5;
  BOOST_TEST(checkGenSpec(spec) == "max_size is less than min_size");
  spec = boAlphaSpec();
  spec.region = XYPolygon();
  BOOST_TEST(checkGenSpec(spec) == "the region is not convex");
  std::mt19937 rng(1);
  BOOST_TEST(generateObstacles(spec, rng).empty());
  spec = boAlphaSpec();
  spec.first_id = 7;
  const auto obs = generateObstacles(spec, rng);
  BOOST_REQUIRE(!obs.empty());
  BOOST_TEST(obs[0].label() == "ob_7");
}
