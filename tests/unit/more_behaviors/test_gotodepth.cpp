#include <boost/test/unit_test.hpp>
#include <string>

#include "BehaviorTestHelm.h"
#include "DepthSchedule.h"

namespace {
IvPDomain depthOnly() {
  IvPDomain d;
  d.addDomain("depth", 0, 500, 501);
  return d;
}
}  // namespace

BOOST_AUTO_TEST_CASE(depth_schedule_parsing) {
  DepthSchedule s;
  BOOST_CHECK(s.setLevels("40,60:30,45:20,45"));
  BOOST_CHECK_EQUAL(s.target(), 40);
  BOOST_CHECK(s.setLevels("20"));  // no time: held 0 s (guide 33.2.3)
  BOOST_CHECK(s.update(19.5, 0).finished);
  BOOST_CHECK(!s.setLevels("20,x"));
  BOOST_CHECK(!s.setLevels("-5,10"));
  BOOST_CHECK(!s.setLevels(""));
}

// Guide 33.2.2: target 100 with capture_delta 5 is achieved at 95, and the behavior keeps
// asking for 100 while it holds it. A target passed between two iterations is achieved too.
BOOST_AUTO_TEST_CASE(depth_schedule_capture) {
  DepthSchedule s;
  s.setLevels("100,10:50,5");
  s.setCaptureDelta(5);
  BOOST_CHECK(!s.update(90, 1).captured);
  BOOST_CHECK(s.update(95.5, 2).captured);
  BOOST_CHECK_EQUAL(s.target(), 100);
  BOOST_CHECK(!s.update(99, 11).captured);
  BOOST_CHECK_EQUAL(s.target(), 100);
  s.update(99, 12);  // 10 s held: the next depth
  BOOST_CHECK_EQUAL(s.target(), 50);
  BOOST_CHECK(!s.update(70, 13).captured);
  BOOST_CHECK(s.update(40, 14).captured);  // 70 -> 40 passes 50
  const auto last = s.update(45, 19);
  BOOST_CHECK(last.finished && !last.captured);
}

// The behavior in a helm: GTD_<capture_flag> counts captures (on through repeats), the
// decision steps through the depths, the endflag comes after the last hold, and the
// behavior dies.
BOOST_AUTO_TEST_CASE(gotodepth_steps_through_its_depths) {
  CleanHelm h(
      "Behavior = BHV_GoToDepth\n{\n name = gtd\n depth = 10,3:5\n capture_flag = DEPTH_ACHIEVED\n"
      " repeat = 1\n endflag = DIVES = done\n}\n",
      depthOnly());
  h.mail("NAV_DEPTH", 0.0);
  auto r = h.step();  // t=1
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 10);
  h.mail("NAV_DEPTH", 9.5);
  r = h.step();  // t=2: within 1 m (the default capture_delta)
  BOOST_CHECK_EQUAL(lastPost(r, "GTD_DEPTH_ACHIEVED"), "1");
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 10);
  r = h.step();  // t=3
  r = h.step();  // t=4
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 10);
  r = h.step();  // t=5: 3 s held
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 5);
  h.mail("NAV_DEPTH", 5.2);
  r = h.step();  // captured, no hold: the second pass
  BOOST_CHECK_EQUAL(lastPost(r, "GTD_DEPTH_ACHIEVED"), "2");
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 10);
  h.mail("NAV_DEPTH", 10.0);
  r = h.step();
  BOOST_CHECK_EQUAL(lastPost(r, "GTD_DEPTH_ACHIEVED"), "3");
  for (int i = 0; i < 3; ++i) r = h.step();
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 5);
  h.mail("NAV_DEPTH", 5.0);
  r = h.step();
  BOOST_CHECK_EQUAL(lastPost(r, "GTD_DEPTH_ACHIEVED"), "4");
  BOOST_CHECK_EQUAL(lastPost(r, "DIVES"), "done");
  BOOST_CHECK(!r.decided);
  BOOST_CHECK(h.engine().getBehaviorNames().empty());
}

// perpetual: the sequence starts over and the capture count with it (guide 33.2.1, 33.2.5).
BOOST_AUTO_TEST_CASE(gotodepth_perpetual_starts_over) {
  CleanHelm h(
      "Behavior = BHV_GoToDepth\n{\n name = gtd\n depth = 10\n capture_flag = AT\n"
      " perpetual = true\n endflag = DIVES = done\n}\n",
      depthOnly());
  h.mail("NAV_DEPTH", 10.0);
  auto r = h.step();
  BOOST_CHECK_EQUAL(lastPost(r, "GTD_AT"), "1");
  BOOST_CHECK_EQUAL(lastPost(r, "DIVES"), "done");
  r = h.step();
  BOOST_CHECK_EQUAL(lastPost(r, "GTD_AT"), "1");  // counted from zero again
  BOOST_CHECK_EQUAL(h.engine().getBehaviorNames().size(), 1u);
}

BOOST_AUTO_TEST_CASE(gotodepth_function_and_errors) {
  LoneBehavior g("BHV_GoToDepth", depthOnly(), {{"depth", "40,60"}});
  g.buffer.setValue("NAV_DEPTH", 0.0);
  const auto f = g.run();
  BOOST_REQUIRE(f);
  double best = 0, off = 0;
  BOOST_REQUIRE(f->evalPoint({40}, best));
  BOOST_REQUIRE(f->evalPoint({60}, off));
  BOOST_CHECK_EQUAL(best, 100);
  BOOST_CHECK_LT(off, best);

  PluginHelm bad("Behavior = BHV_GoToDepth\n{\n depth = deep\n}\n", depthOnly());
  BOOST_REQUIRE_EQUAL(bad.problems().size(), 1u);
  BOOST_CHECK_EQUAL(
      bad.problems()[0],
      "test.bhv: Line 3: depth = deep (expected depth,secs:depth,secs:... with non-negative numbers)");
  PluginHelm none("Behavior = BHV_GoToDepth\n{\n name = g\n}\n", depthOnly());
  BOOST_REQUIRE(none.problems().empty());
  none.mail("NAV_DEPTH", 3.0);
  BOOST_CHECK_NE(lastPost(none.step(), "BHV_ERROR").find("no depth given"), std::string::npos);
}
