#include <boost/test/unit_test.hpp>

#include "AppCommandLine.h"

namespace {
AppCommandLine parse(std::vector<std::string> args) {
  args.insert(args.begin(), "uTest");
  return AppCommandLine::parse(args);
}
}  // namespace

BOOST_AUTO_TEST_CASE(mission_file_and_positional_alias) {
  AppCommandLine cl = parse({"alpha.moos", "uTest_2"});
  BOOST_CHECK_EQUAL(cl.program, "uTest");
  BOOST_CHECK_EQUAL(cl.mission_file, "alpha.moos");
  BOOST_CHECK_EQUAL(cl.alias, "uTest_2");
  BOOST_CHECK_EQUAL(parse({"a.moos", "b.moos++"}).mission_file, "b.moos++");
}

BOOST_AUTO_TEST_CASE(later_alias_wins) {
  BOOST_CHECK_EQUAL(parse({"k.moos", "pHelmIvP", "--alias=pHelmIvP_Standby"}).alias,
                    "pHelmIvP_Standby");
  BOOST_CHECK_EQUAL(parse({"--alias=first", "second"}).alias, "second");
}

BOOST_AUTO_TEST_CASE(a_switch_in_second_place_is_not_an_alias) {
  AppCommandLine cl = parse({"m.moos", "--moos_quiet"});
  BOOST_CHECK(cl.alias.empty());
  BOOST_CHECK(cl.flag("moos_quiet"));
}

BOOST_AUTO_TEST_CASE(help_example_interface_version) {
  BOOST_CHECK(parse({"-h"}).help);
  BOOST_CHECK(parse({"--help"}).help);
  BOOST_CHECK(parse({"-e"}).example);
  BOOST_CHECK(parse({"--example"}).example);
  BOOST_CHECK(parse({"-i"}).interface);
  BOOST_CHECK(parse({"--interface"}).interface);
  BOOST_CHECK(parse({"-v"}).version);
  BOOST_CHECK(parse({"--version"}).version);
  BOOST_CHECK(!parse({"m.moos"}).help);
}

BOOST_AUTO_TEST_CASE(core_variables_options_flags) {
  AppCommandLine cl =
      parse({"m.moos", "x", "--moos_port=9001", "--moos_host=10.0.0.1", "--moos_app_name", "NAME",
             "--moos_comms_tick", "20", "--moos_no_comms", "free", "--moos_file=other.moos"});
  BOOST_CHECK_EQUAL(cl.value("moos_port").value(), "9001");
  BOOST_CHECK_EQUAL(cl.value("moos_host").value(), "10.0.0.1");
  BOOST_CHECK_EQUAL(cl.options.at("moos_app_name"), "NAME");
  BOOST_CHECK_EQUAL(cl.options.at("moos_comms_tick"), "20");
  BOOST_CHECK(cl.flag("moos_no_comms"));
  BOOST_CHECK_EQUAL(cl.mission_file, "other.moos");
  BOOST_REQUIRE_EQUAL(cl.free.size(), 1u);
  BOOST_CHECK_EQUAL(cl.free[0], "free");
  BOOST_CHECK(!cl.value("nothing"));
}

BOOST_AUTO_TEST_CASE(time_warp_spellings) {
  BOOST_CHECK_EQUAL(parse({"--moos_time_warp=10"}).timeWarp().value(), 10);
  BOOST_CHECK_EQUAL(parse({"--MOOSTimeWarp=25"}).timeWarp().value(), 25);
  BOOST_CHECK(!parse({"--MOOSTimeWarp=abc"}).timeWarp());
  BOOST_CHECK(!parse({"--MOOSTimeWarp=-2"}).timeWarp());
  BOOST_CHECK(!parse({"m.moos"}).timeWarp());
}

BOOST_AUTO_TEST_CASE(odd_input_does_not_crash) {
  AppCommandLine cl = parse({"", "-", "--", "--=x", "--moos_app_name"});
  BOOST_CHECK(cl.mission_file.empty());
  const char* argv[] = {"p", nullptr};
  BOOST_CHECK_EQUAL(AppCommandLine::parse(2, argv).args.size(), 1u);
  BOOST_CHECK(AppCommandLine::parse(std::vector<std::string>{}).args.empty());
}
