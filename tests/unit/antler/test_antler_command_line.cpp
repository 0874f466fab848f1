#include <boost/test/unit_test.hpp>

#include "AntlerCommandLine.h"

using Mode = AntlerCommandLine::Mode;

BOOST_AUTO_TEST_CASE(forms) {
  AntlerCommandLine cl = AntlerCommandLine::parse({"alpha.moos"});
  BOOST_CHECK(cl.mode == Mode::Primary);
  BOOST_CHECK_EQUAL(cl.mission_file, "alpha.moos");
  BOOST_CHECK(!cl.needsMissionCopy());

  cl = AntlerCommandLine::parse({"--MOOSTimeWarp=10", "alpha.moos", "MOOSDB  pLogger,pHelm"});
  BOOST_CHECK(cl.mode == Mode::Filtered);
  BOOST_REQUIRE_EQUAL(cl.filter.size(), 2u);
  BOOST_CHECK_EQUAL(cl.filter[1], "pLogger,pHelm");  // commas do not split
  BOOST_REQUIRE_EQUAL(cl.overloads.size(), 1u);
  BOOST_CHECK_EQUAL(cl.overloads[0].first, "MOOSTimeWarp");
  BOOST_CHECK_EQUAL(cl.overloads[0].second, "10");
  BOOST_CHECK(cl.needsMissionCopy());

  cl = AntlerCommandLine::parse({"localhost", "9000", "drone1"});
  BOOST_CHECK(cl.mode == Mode::Drone);
  BOOST_CHECK_EQUAL(cl.antler_name, "drone1");

  BOOST_CHECK(AntlerCommandLine::parse({}).mode == Mode::Usage);
  BOOST_CHECK(AntlerCommandLine::parse({"a", "b", "c", "d"}).mode == Mode::Usage);
}

BOOST_AUTO_TEST_CASE(quiet_terse_and_bad_switches) {
  AntlerCommandLine cl = AntlerCommandLine::parse({"a.moos", "--QUIET"});
  BOOST_CHECK(cl.quiet);
  BOOST_CHECK(cl.needsMissionCopy());
  cl = AntlerCommandLine::parse({"a.moos", "--Terse"});
  BOOST_CHECK(cl.terse);
  cl = AntlerCommandLine::parse({"a.moos", "--nogui"});
  BOOST_CHECK(cl.mode == Mode::Error);
  BOOST_CHECK_EQUAL(cl.error,
                    "error incomplete overloading of parameter  --nogui=value (are there "
                    "extraneous whitespaces?)");
}

BOOST_AUTO_TEST_CASE(help_and_version) {
  BOOST_CHECK(AntlerCommandLine::parse({"--help"}).mode == Mode::Help);
  BOOST_CHECK(AntlerCommandLine::parse({"a.moos", "-h"}).mode == Mode::Help);
  BOOST_CHECK(AntlerCommandLine::parse({"-v"}).mode == Mode::Version);
  BOOST_CHECK(AntlerCommandLine::parse({"--version", "--nogui"}).mode == Mode::Version);
}
