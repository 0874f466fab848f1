#include <boost/test/unit_test.hpp>
#include <string>

#include "BehaviorTestHelm.h"
#include "HeadingHistory.h"
#include "IvPTestUtils.h"

// Guide 34.2: the average wraps ({350, 10} is 0, not 180), and only the last memory_time
// seconds count.
BOOST_AUTO_TEST_CASE(heading_history_average) {
  HeadingHistory h(60);
  h.add(0, 350);
  h.add(1, 10);
  BOOST_REQUIRE(h.average());
  BOOST_CHECK_SMALL(*h.average(), 1e-9);
  HeadingHistory g(60);
  g.add(0, 90);
  g.add(1, 180);
  BOOST_CHECK_CLOSE(*g.average(), 135, 1e-9);
  g.add(61.5, 300);  // 90 and 180 are now older than 60 s
  BOOST_CHECK_EQUAL(g.size(), 1u);
  BOOST_CHECK_CLOSE(*g.average(), 300, 1e-9);
  HeadingHistory opposite(60);
  opposite.add(0, 0);
  opposite.add(1, 180);
  BOOST_CHECK(!opposite.average());
  BOOST_CHECK(!HeadingHistory(60).average());
}

// Figure 99: heading history 225, turn_range 30: headings within 30 degrees of 225 are
// favoured, the rest penalised sharply.
BOOST_AUTO_TEST_CASE(memory_turn_limit_function) {
  LoneBehavior m("BHV_MemoryTurnLimit", courseSpeedDomain(),
                 {{"memory_time", "60"}, {"turn_range", "30"}});
  m.buffer.setValue("NAV_HEADING", 225.0);
  const auto f = m.run();
  BOOST_REQUIRE(f);
  BOOST_REQUIRE_EQUAL(f->getDim(), 1);
  BOOST_CHECK_EQUAL(f->getVarName(0), "course");
  for (double h : {195.0, 210.0, 225.0, 240.0, 255.0})
    BOOST_CHECK_GE(ivptest::at(f.get(), h), 95 - 1e-9);
  for (double h : {0.0, 90.0, 180.0, 185.0, 265.0, 300.0})
    BOOST_CHECK_SMALL(ivptest::at(f.get(), h), 1e-9);

  // Either parameter unset (-1): no function.
  LoneBehavior unset("BHV_MemoryTurnLimit", courseSpeedDomain(), {{"memory_time", "60"}});
  unset.buffer.setValue("NAV_HEADING", 225.0);
  BOOST_CHECK(!unset.run());
}

// With a waypoint-like wish for heading 90 against a history of 225, the helm turns only
// to the edge of the allowed range, and MEM_TURN_AVG reports the rounded average.
BOOST_AUTO_TEST_CASE(memory_turn_limit_limits_the_turn) {
  CleanHelm h(
      "Behavior = BHV_MemoryTurnLimit\n{\n name = mtl\n memory_time = 60\n turn_range = 30\n}\n"
      "Behavior = BHV_ConstantHeading\n{\n name = ch\n heading = 90\n basewidth = 180\n"
      " duration = no-time-limit\n}\n"
      "Behavior = BHV_ConstantSpeed\n{\n name = cs\n speed = 2\n duration = no-time-limit\n}\n");
  HelmIterationResult r;
  std::vector<std::string> averages;
  for (double heading : {224.6, 225.0, 225.4}) {
    h.mail("NAV_HEADING", heading);
    r = h.step();
    for (const auto& a : postsOf(r, "MEM_TURN_AVG")) averages.push_back(a);
  }
  // 224.6, then 224.8, then 225: the same rounded value, posted once.
  BOOST_CHECK((averages == std::vector<std::string>{"225"}));
  BOOST_CHECK_CLOSE(r.decision.at("course"), 195, 1e-9);
}
