#include <boost/test/unit_test.hpp>
#include <string>

#include "BehaviorTestHelm.h"
#include "IvPTestUtils.h"

// Every speed up to max_speed is as good, faster ones lose all utility over `tolerance`.
BOOST_AUTO_TEST_CASE(max_speed_function) {
  LoneBehavior m("BHV_MaxSpeed", courseSpeedDomain(), {{"max_speed", "1.5"}, {"tolerance", "0.5"}});
  const auto f = m.run();
  BOOST_REQUIRE(f);
  BOOST_REQUIRE_EQUAL(f->getDim(), 1);
  BOOST_CHECK_EQUAL(f->getVarName(0), "speed");
  BOOST_CHECK_CLOSE(ivptest::at(f.get(), 0), 100, 1e-9);
  BOOST_CHECK_CLOSE(ivptest::at(f.get(), 1.5), 100, 1e-9);
  BOOST_CHECK_CLOSE(ivptest::at(f.get(), 1.7), 60, 1e-6);
  BOOST_CHECK_SMALL(ivptest::at(f.get(), 2.0), 1e-9);
  BOOST_CHECK_SMALL(ivptest::at(f.get(), 4.0), 1e-9);
}

// Against a wish for 3 m/s the ceiling wins at its own value; the slack is posted.
BOOST_AUTO_TEST_CASE(max_speed_caps_the_decision) {
  CleanHelm h(
      "Behavior = BHV_MaxSpeed\n{\n name = ms\n pwt = 200\n max_speed = 1.5\n tolerance = 0.5\n"
      " speed_slack_var = SPEED_SLACK\n}\n"
      "Behavior = BHV_ConstantSpeed\n{\n name = cs\n speed = 3\n basewidth = 4\n"
      " duration = no-time-limit\n}\n"
      "Behavior = BHV_ConstantHeading\n{\n name = ch\n heading = 45\n duration = "
      "no-time-limit\n}\n");
  h.mail("NAV_SPEED", 1.2);
  const auto r = h.step();
  BOOST_CHECK_CLOSE(r.decision.at("speed"), 1.5, 1e-9);
  BOOST_CHECK_EQUAL(lastPost(r, "SPEED_SLACK"), "0.3");
}

BOOST_AUTO_TEST_CASE(max_speed_errors) {
  PluginHelm bad("Behavior = BHV_MaxSpeed\n{\n max_speed = fast\n}\n");
  BOOST_REQUIRE_EQUAL(bad.problems().size(), 1u);
  BOOST_CHECK_EQUAL(bad.problems()[0],
                    "test.bhv: Line 3: max_speed = fast (expected a non-negative speed in m/s)");
  PluginHelm unset("Behavior = BHV_MaxSpeed\n{\n name = ms\n}\n");
  BOOST_REQUIRE(unset.problems().empty());
  BOOST_CHECK_NE(lastPost(unset.step(), "BHV_ERROR").find("max_speed is not set"),
                 std::string::npos);
}
