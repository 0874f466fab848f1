// pEchoVar against a real MOOSDB at warp 10: an echo held behind its condition posts only
// the latest value once the condition holds (guide 57.2.4), numbers stay numbers, and a
// flip re-maps a node report (57.2.2).
#include <boost/test/unit_test.hpp>

#include "LiveMission.h"
#include "MOOSTime.h"
#include "TestProcess.h"

using namespace moos::test;

BOOST_AUTO_TEST_CASE(held_echo_flip_and_types_over_the_wire) {
  constexpr double kWarp = 10;
  MOOSDBProcess db({"--moos_time_warp=10"}, "Community = alpha\n");
  SetMOOSTimeWarp(kWarp);
  LiveMission mission(db, kWarp,
                      "ProcessConfig = pEchoVar\n{\n  AppTick = 10\n  CommsTick = 10\n"
                      "  echo = FOO -> BAR\n  echo = NUM -> NUM_COPY\n"
                      "  condition = DEGREES <= 32\n"
                      "  flip:1 = source_variable = NODE_REPORT_LOCAL\n"
                      "  flip:1 = dest_variable = POS\n  flip:1 = dest_separator = ;\n"
                      "  flip:1 = filter = type == kayak\n"
                      "  flip:1 = component = X -> x\n  flip:1 = component = Y -> y\n}\n");
  Observer obs(db.port(), "echo_watch", {"BAR", "NUM_COPY", "POS", "APPCAST"});
  TestProcess app("pEchoVar", {mission.path});
  // Its first appcast goes out unasked once it is connected and registered.
  BOOST_REQUIRE_MESSAGE(obs.waitFor([&] { return !obs.on("APPCAST").empty(); }, 20),
                        app.errorOutput());

  for (const char* fruit : {"apples", "pears", "grapes"}) obs.client().notify("FOO", fruit);
  obs.client().notify("NUM", 7.5);
  obs.client().notify("DEGREES", 40.0);
  BOOST_TEST(!obs.waitFor([&] { return !obs.on("BAR").empty(); }, 1.0));  // still held

  obs.client().notify("DEGREES", 30.0);
  BOOST_REQUIRE(obs.waitForValue("BAR", "grapes", 10));
  BOOST_REQUIRE(obs.waitFor([&] { return !obs.on("NUM_COPY").empty(); }, 10));
  BOOST_TEST(obs.on("NUM_COPY")[0].IsDouble());
  BOOST_TEST(obs.on("NUM_COPY")[0].GetDouble() == 7.5);

  obs.client().notify("NODE_REPORT_LOCAL", "NAME=alpha,X=10,Y=-20,SPD=2,TYPE=uuv");
  obs.client().notify("NODE_REPORT_LOCAL", "NAME=alpha,X=12,Y=-21,SPD=2,TYPE=kayak");
  obs.client().notify("FOO", "kiwis");
  BOOST_REQUIRE(obs.waitForValue("BAR", "kiwis", 10));
  BOOST_REQUIRE(obs.waitForValue("POS", "x=12;y=-21", 10));
  BOOST_TEST(obs.on("POS").size() == 1u);  // the uuv's report fails the filter
  std::vector<std::string> bars;
  for (const CMOOSMsg& m : obs.on("BAR")) bars.push_back(m.GetString());
  BOOST_TEST(bars == (std::vector<std::string>{"grapes", "kiwis"}),
             boost::test_tools::per_element());
}
