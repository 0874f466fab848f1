#include <boost/test/unit_test.hpp>
#include <cmath>

#include "CurrentField.h"

BOOST_AUTO_TEST_CASE(parses_both_sample_forms_radius_and_comments) {
  std::vector<std::string> problems;
  const CurrentField f = CurrentField::fromText(
      "// bravo current\n\nradius = 40\n0, 0, 90, 0.5   // east\n"
      "x=100,y=0,xdot=0,ydot=-1\n",
      problems);
  BOOST_TEST(problems.empty());
  BOOST_REQUIRE(f.samples().size() == 2u);
  BOOST_TEST(f.samples()[0].ang() == 90.0);
  BOOST_TEST(f.samples()[0].mag() == 0.5);
  BOOST_TEST(f.samples()[1].ang() == 180.0);
  BOOST_TEST(f.radius() == 40.0);
  BOOST_TEST(f.summary() == "samples=2,radius=40");
}

BOOST_AUTO_TEST_CASE(bad_lines_are_named_and_skipped) {
  std::vector<std::string> problems;
  const CurrentField f =
      CurrentField::fromText("0, 0, 90\nradius = -3\n1, 2, east, 4\n5,5,0,1\n", problems);
  BOOST_TEST(f.samples().size() == 1u);
  BOOST_REQUIRE(problems.size() == 3u);
  BOOST_TEST(problems[0].find("line 1: expected x, y, heading, magnitude") == 0u, problems[0]);
  BOOST_TEST(problems[1].find("line 2: expected radius") == 0u, problems[1]);
  BOOST_TEST(problems[2].find("line 3:") == 0u, problems[2]);
  BOOST_TEST(f.summary() == "samples=1,radius=unlimited");
}

BOOST_AUTO_TEST_CASE(drift_is_the_inverse_distance_weighted_mean) {
  std::vector<std::string> problems;
  CurrentField f = CurrentField::fromText("0,0,90,1\n100,0,0,1\n", problems);
  auto at_sample = f.driftAt(0, 0);
  BOOST_REQUIRE(at_sample);
  BOOST_TEST(at_sample->ang() == 90.0);
  BOOST_TEST(at_sample->mag() == 1.0);
  // Half way between: equal weights, east + north => 45 degrees, |v| = sqrt(2)/2.
  auto middle = f.driftAt(50, 0);
  BOOST_REQUIRE(middle);
  BOOST_TEST(middle->ang() == 45.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(middle->mag() == std::sqrt(2.0) / 2, boost::test_tools::tolerance(1e-9));
  // A quarter of the way: weight 3:1 towards the east sample.
  auto quarter = f.driftAt(25, 0);
  BOOST_REQUIRE(quarter);
  BOOST_TEST(quarter->xdot() == 0.75, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(quarter->ydot() == 0.25, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(outside_the_radius_there_is_no_current) {
  std::vector<std::string> problems;
  CurrentField f = CurrentField::fromText("radius=10\n0,0,90,1\n100,0,0,1\n", problems);
  BOOST_TEST(!f.driftAt(50, 0).has_value());
  auto near_east = f.driftAt(5, 0);  // only the first sample is in range
  BOOST_REQUIRE(near_east);
  BOOST_TEST(near_east->ang() == 90.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(near_east->mag() == 1.0, boost::test_tools::tolerance(1e-9));
}
