#include <boost/test/unit_test.hpp>

#include "PickPosOptions.h"

namespace {
std::optional<PickPosOptions> parse(const std::vector<std::string>& args) {
  std::string error;
  return PickPosOptions::parse(args, error);
}
std::string errorOf(const std::vector<std::string>& args) {
  std::string error;
  PickPosOptions::parse(args, error);
  return error;
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_forms_the_mission_scripts_use) {
  auto spd = parse({"--amt=2", "--spd=2:2"});
  BOOST_REQUIRE(spd);
  BOOST_TEST(spd->amt == 2u);
  BOOST_TEST((spd->kind == PickPosOptions::Kind::Speeds));
  BOOST_TEST(spd->spd_min == 2.0);
  BOOST_TEST(spd->spd_max == 2.0);
  BOOST_TEST((parse({"--amt=2", "--vnames"})->kind == PickPosOptions::Kind::Names));
  BOOST_TEST((parse({"--amt=2", "--colors"})->kind == PickPosOptions::Kind::Colors));
  auto list = parse({"--vnames=kobe, tom,bernie", "-r"});
  BOOST_TEST(list->names == std::vector<std::string>({"kobe", "tom", "bernie"}),
             boost::test_tools::per_element());
  BOOST_TEST(list->reverse_names);
  auto grps = parse({"--amt=4", "--grps=alpha,alpha,bravo:alt"});
  BOOST_TEST(grps->groups == std::vector<std::string>({"alpha", "alpha", "bravo"}),
             boost::test_tools::per_element());
  BOOST_TEST(grps->groups_alternate);
}

BOOST_AUTO_TEST_CASE(positions_with_headings_and_snaps) {
  auto p = parse({"--amt=2", "--poly=-30,-30:-30,-135:15,-135:10,-30", "--hdg=75,-100,0",
                  "--buffer=5", "--psnap=1", "--seed=7"});
  BOOST_REQUIRE(p);
  BOOST_TEST((p->kind == PickPosOptions::Kind::Positions));
  BOOST_TEST(p->polygon == "-30,-30:-30,-135:15,-135:10,-30");
  BOOST_TEST(*p->toward_x == 75.0);
  BOOST_TEST(*p->toward_y == -100.0);
  BOOST_TEST(p->heading_spread == 0.0);
  BOOST_TEST(p->buffer == 5.0);
  BOOST_TEST(p->psnap == 1.0);
  BOOST_TEST(*p->seed == 7u);
  BOOST_TEST(*parse({"--polygon=0,0:10,0:10,10", "--hdg=180"})->heading == 180.0);
}

BOOST_AUTO_TEST_CASE(bad_command_lines_say_why) {
  BOOST_TEST(errorOf({"--amt=2"}).find("nothing to pick") == 0u);
  BOOST_TEST(errorOf({"--amt=0", "--vnames"}).find("bad --amt") == 0u);
  BOOST_TEST(errorOf({"--vnames", "--colors"}) == "pick one kind of thing at a time");
  BOOST_TEST(errorOf({"--spd=4:1"}).find("bad --spd") == 0u);
  BOOST_TEST(errorOf({"--hdg=1,2", "--poly=0,0:1,0:1,1"}).find("bad --hdg") == 0u);
  BOOST_TEST(errorOf({"--vnames", "--frobnicate"}).find("unknown option --frobnicate") == 0u);
  BOOST_TEST(parse({"--help"})->help);  // nothing to pick is fine for --help
}
