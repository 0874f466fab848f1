#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "MBUtils.h"
#include "PickPos.h"
#include "XYFormatUtils.h"

namespace {
std::vector<std::string> pick(const std::vector<std::string>& args, unsigned seed = 1) {
  std::string error;
  auto o = PickPosOptions::parse(args, error);
  BOOST_REQUIRE_MESSAGE(o, error);
  std::mt19937 rng(seed);
  auto lines = pickLines(*o, rng, error);
  BOOST_REQUIRE_MESSAGE(lines, error);
  return *lines;
}
std::string pickError(const std::vector<std::string>& args) {
  std::string error;
  auto o = PickPosOptions::parse(args, error);
  std::mt19937 rng(1);
  if (o) pickLines(*o, rng, error);
  return error;
}
double field(const std::string& line, const std::string& name) {
  for (const std::string& kv : parseString(line, ','))
    if (strBegins(kv, name + "=")) return std::stod(kv.substr(name.size() + 1));
  BOOST_FAIL("no " << name << " in " << line);
  return 0;
}
}  // namespace

BOOST_AUTO_TEST_CASE(names_and_colors_come_from_the_fixed_lists_in_order) {
  BOOST_TEST(pick({"--amt=3", "--vnames"}) == std::vector<std::string>({"abe", "ben", "cal"}),
             boost::test_tools::per_element());
  const auto many = pick({"--amt=54", "--vnames"});
  BOOST_TEST(many[51] == "zahl");
  BOOST_TEST(many[52] == "abe");  // wraps around
  BOOST_TEST(
      pick({"--amt=3", "--vnames", "-r"}) == std::vector<std::string>({"zahl", "york", "xane"}),
      boost::test_tools::per_element());
  BOOST_TEST(
      pick({"--amt=2", "--vnames=kobe,tom,bernie"}) == std::vector<std::string>({"kobe", "tom"}),
      boost::test_tools::per_element());
  BOOST_TEST(pick({"--amt=4", "--colors"}) ==
                 std::vector<std::string>({"yellow", "red", "dodger_blue", "green"}),
             boost::test_tools::per_element());
  BOOST_TEST(pick({"--amt=31", "--colors"})[30] == "yellow");
}

BOOST_AUTO_TEST_CASE(speeds_are_in_range_and_snapped) {
  BOOST_TEST(pick({"--amt=3", "--spd=2:2"}) == std::vector<std::string>({"2", "2", "2"}),
             boost::test_tools::per_element());
  std::set<std::string> seen;
  for (const std::string& s : pick({"--amt=200", "--spd=1:4"})) {
    const double v = std::stod(s);
    BOOST_TEST(v >= 1.0);
    BOOST_TEST(v <= 4.0);
    BOOST_TEST((s.find('.') == std::string::npos || s.size() - s.find('.') == 2), s);
    seen.insert(s);
  }
  BOOST_TEST(seen.size() > 10u);  // random, not one value
}

BOOST_AUTO_TEST_CASE(groups_in_turn_or_in_blocks) {
  BOOST_TEST(pick({"--amt=4", "--grps=alpha,alpha,bravo:alt"}) ==
                 std::vector<std::string>({"alpha", "alpha", "bravo", "alpha"}),
             boost::test_tools::per_element());
  BOOST_TEST(pick({"--amt=4", "--grps=red,blue"}) ==
                 std::vector<std::string>({"red", "red", "blue", "blue"}),
             boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(positions_lie_in_the_polygon_apart_and_with_one_decimal) {
  const std::string spec = "-30,-30:-30,-135:15,-135:10,-30";
  const XYPolygon poly = string_to_poly_general(spec);
  const auto lines = pick({"--amt=20", "--poly=" + spec});
  BOOST_REQUIRE(lines.size() == 20u);
  for (size_t i = 0; i < lines.size(); ++i) {
    const double x = field(lines[i], "x"), y = field(lines[i], "y");
    BOOST_TEST(poly.contains(x, y), lines[i]);
    BOOST_TEST(lines[i].rfind("x=", 0) == 0u);
    for (size_t j = 0; j < i; ++j)
      BOOST_TEST(std::hypot(x - field(lines[j], "x"), y - field(lines[j], "y")) >= 10.0);
  }
  BOOST_TEST(pickError({"--amt=50", "--poly=0,0:5,0:5,5:0,5"}).find("could not place") == 0u);
  BOOST_TEST(pickError({"--poly=nonsense"}).find("bad polygon") == 0u);
}

BOOST_AUTO_TEST_CASE(headings_point_at_the_given_spot) {
  // The original's sample: from (-23,-34.9) and (10.5,-107) towards (75,-100).
  const std::string file = (std::filesystem::temp_directory_path() /
                            ("pickpos_test_" + std::to_string(::getpid()) + ".txt"))
                               .string();
  std::ofstream(file) << "x=-23,y=-34.9\n";
  BOOST_TEST(pick({"--amt=1", "--posfile=" + file, "--hdg=75,-100,0"}) ==
                 std::vector<std::string>({"x=-23,y=-34.9,heading=124"}),
             boost::test_tools::per_element());
  std::ofstream(file) << "x=10.5,y=-107\n// a comment\n\n";
  BOOST_TEST(pick({"--amt=1", "--posfile=" + file, "--hdg=75,-100,0"})[0] ==
             "x=10.5,y=-107,heading=84");
  BOOST_TEST(pickError({"--amt=2", "--posfile=" + file}).find("has 1 positions, 2 wanted") !=
             std::string::npos);
  std::remove(file.c_str());
  for (const std::string& line : pick({"--amt=5", "--poly=0,0:100,0:100,100:0,100", "--hdg=90"}))
    BOOST_TEST(field(line, "heading") == 90.0);
  for (const std::string& line :
       pick({"--amt=5", "--poly=0,0:100,0:100,100:0,100", "--hdg=200,50,20"})) {
    const double h = field(line, "heading");
    BOOST_TEST(h >= 50.0);  // east, give or take 20 degrees (and the spot's offset)
    BOOST_TEST(h <= 130.0);
  }
}
