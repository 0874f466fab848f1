#include <boost/test/unit_test.hpp>
#include <string>

#include "DepthHelm.h"
#include "PluginHelm.h"

BOOST_AUTO_TEST_CASE(max_depth_slack_posted_only_while_running) {
  PluginHelm h(
      "Behavior = BHV_MaxDepth\n{\n name = md\n condition = GO = true\n max_depth = 80\n"
      " basewidth = 20\n depth_slack_var = DEPTH_SLACK\n}\n"
      "Behavior = BHV_ConstantDepth\n{\n depth = 95\n duration = no-time-limit\n"
      " basewidth = 400\n}\n",
      depthDomain(false));
  BOOST_REQUIRE_MESSAGE(h.problems().empty(), h.problems().front());
  h.mail("NAV_DEPTH", 30.0);
  auto r = h.step();
  BOOST_CHECK_EQUAL(lastPost(r, "DEPTH_SLACK"), "");
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 95);
  h.mail("GO", "true");
  r = h.step();
  BOOST_CHECK_EQUAL(lastPost(r, "DEPTH_SLACK"), "50");
  // Equal weights, but the ceiling falls faster past 80 m than the wide peak rises.
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 80);
}

BOOST_AUTO_TEST_CASE(max_depth_configuration_errors) {
  PluginHelm bad("Behavior = BHV_MaxDepth\n{\n max_depth = 7\n tolerance = -1\n}\n",
                 depthDomain(false));
  BOOST_REQUIRE_EQUAL(bad.problems().size(), 1u);
  BOOST_CHECK_EQUAL(bad.problems()[0],
                    "test.bhv: Line 4: tolerance = -1 (expected a non-negative width in meters)");
  PluginHelm unset("Behavior = BHV_MaxDepth\n{\n name = md\n tolerance = 5\n}\n",
                   depthDomain(false));
  BOOST_REQUIRE(unset.problems().empty());
  const auto r = unset.step();
  BOOST_CHECK_NE(lastPost(r, "BHV_ERROR").find("max_depth is not set"), std::string::npos);
  BOOST_CHECK(!r.decided);
}

// Linear grade from the depth noted at the outset, with the observed speed as ascent speed,
// and the status variables renamed.
BOOST_AUTO_TEST_CASE(periodic_surface_linear_ascent) {
  PluginHelm h(
      "Behavior = BHV_PeriodicSurface\n{\n name = ps\n pwt = 1000\n period = 0\n"
      " ascent_grade = LINEAR\n zero_speed_depth = 2\n mark_variable = FIX\n"
      " pending_status_var = PS_PENDING\n atsurface_status_var = PS_AT_SURFACE\n}\n" +
          kSpeed2,
      depthDomain(true));
  BOOST_REQUIRE_MESSAGE(h.problems().empty(), h.problems().front());
  h.mail("NAV_DEPTH", 22.0);
  h.mail("NAV_SPEED", 1.6);
  auto r = h.step();
  BOOST_CHECK_EQUAL(lastPost(r, "PS_PENDING"), "0");
  BOOST_CHECK_EQUAL(lastPost(r, "PENDING_SURFACE"), "");
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 0);
  BOOST_CHECK_CLOSE(r.decision.at("speed"), 1.6, 1e-9);
  h.mail("NAV_DEPTH", 12.0);  // half way to zero_speed_depth
  r = h.step();
  BOOST_CHECK_CLOSE(r.decision.at("speed"), 0.8, 1e-9);
  h.mail("NAV_DEPTH", 1.0);
  h.step();
  r = h.step();  // repeated values are filtered, so only the change shows
  BOOST_CHECK_EQUAL(lastPost(r, "PS_AT_SURFACE"), "1");
  BOOST_CHECK_EQUAL(lastPost(r, "TIME_AT_SURFACE"), "");
}

BOOST_AUTO_TEST_CASE(periodic_surface_configuration_errors) {
  PluginHelm h("Behavior = BHV_PeriodicSurface\n{\n ascent_grade = steep\n}\n", depthDomain(true));
  BOOST_REQUIRE_EQUAL(h.problems().size(), 1u);
  BOOST_CHECK_EQUAL(
      h.problems()[0],
      "test.bhv: Line 3: ascent_grade = steep (expected fullspeed, linear, quadratic or quasi)");
  // The guide's Listing 28.19 writes `period = TIME_AT_SURFACE`: not a number of seconds.
  PluginHelm p("Behavior = BHV_PeriodicSurface\n{\n period = TIME_AT_SURFACE\n}\n",
               depthDomain(true));
  BOOST_REQUIRE_EQUAL(p.problems().size(), 1u);
  BOOST_CHECK_EQUAL(
      p.problems()[0],
      "test.bhv: Line 3: period = TIME_AT_SURFACE (expected a non-negative number of seconds)");
  // Section 28.2.2 writes the default as `GPS_UPDATE RECEIVED`: no MOOS name has a space.
  PluginHelm m("Behavior = BHV_PeriodicSurface\n{\n mark_variable = GPS_UPDATE RECEIVED\n}\n",
               depthDomain(true));
  BOOST_REQUIRE_EQUAL(m.problems().size(), 1u);
  BOOST_CHECK_EQUAL(m.problems()[0],
                    "test.bhv: Line 3: mark_variable = GPS_UPDATE RECEIVED (expected a MOOS variable "
                    "name without white space)");
}

// A change on acomms_mark_variable is an awaited event too.
BOOST_AUTO_TEST_CASE(periodic_surface_acomms_mark) {
  PluginHelm h(
      "Behavior = BHV_PeriodicSurface\n{\n name = ps\n pwt = 1000\n period = 30\n"
      " acomms_mark_variable = ACOMMS_RECEIVED\n ascent_speed = 1\n}\n" +
          kSpeed2 + "Behavior = BHV_ConstantDepth\n{\n depth = 10\n duration = no-time-limit\n}\n",
      depthDomain(true));
  BOOST_REQUIRE_MESSAGE(h.problems().empty(), h.problems().front());
  h.mail("NAV_DEPTH", 0.0);
  for (int t = 1; t <= 32; ++t) h.step();  // surfaced at t=31
  h.mail("ACOMMS_RECEIVED", 3.5);
  const auto r = h.step();
  BOOST_CHECK_EQUAL(lastPost(r, "PENDING_SURFACE"), "30");
  BOOST_CHECK_EQUAL(r.decision.at("depth"), 10);  // no longer surfacing
}

// The plugins on their own: the functions they hand the helm.
BOOST_AUTO_TEST_CASE(plugin_functions) {
  IvPDomain domain = depthDomain(true);
  domain.addDomain("course", 0, 359, 360);
  const PluginHelm helm("", domain);
  const BehaviorRegistry& registry = helm.registry();
  InfoBuffer buffer;
  buffer.setValue("NAV_DEPTH", 40.0);
  // One running iteration of a fresh behavior of `type` with these parameters.
  auto runOnce = [&](const std::string& type,
                     const std::vector<std::pair<std::string, std::string>>& params) {
    CreatedBehavior created = registry.create(type, domain);
    BOOST_REQUIRE_MESSAGE(created.behavior, created.error);
    for (const auto& [param, value] : params)
      BOOST_REQUIRE(created.behavior->applyParam(param, value));
    created.behavior->setInfoBuffer(&buffer);
    return std::unique_ptr<IvPFunction>(created.behavior->onRunState());
  };

  // MaxDepth: over depth alone, full utility to max_depth, none past the tolerance.
  const auto ceiling = runOnce("BHV_MaxDepth", {{"max_depth", "7"}, {"tolerance", "1"}});
  BOOST_REQUIRE(ceiling);
  BOOST_CHECK_EQUAL(ceiling->getDim(), 1);
  double value = -1;
  BOOST_REQUIRE(ceiling->evalPoint({7}, value));
  BOOST_CHECK_CLOSE(value, 100, 1e-9);
  BOOST_REQUIRE(ceiling->evalPoint({8}, value));
  BOOST_CHECK_EQUAL(value, 0);

  // PeriodicSurface, ascending: depth and speed coupled, best at the surface and the ascent
  // speed.
  const auto f = runOnce("BHV_PeriodicSurface", {{"period", "0"}, {"ascent_speed", "1.5"}});
  BOOST_REQUIRE(f);
  BOOST_REQUIRE_EQUAL(f->getDim(), 2);
  BOOST_CHECK_EQUAL(f->getVarName(0), "depth");
  double best = 0, deep = 0, slow = 0;
  BOOST_REQUIRE(f->evalPoint({0, 1.5}, best));
  BOOST_REQUIRE(f->evalPoint({40, 1.5}, deep));
  BOOST_REQUIRE(f->evalPoint({0, 0.5}, slow));
  BOOST_CHECK_EQUAL(best, 100);
  BOOST_CHECK_LT(deep, best);
  BOOST_CHECK_LT(slow, best);
}

// The original's ConstantDepth posts depth_mismatch_var while idle too (the guide says only
// while running), so a mission can pick its first mode from it before the behavior runs.
BOOST_AUTO_TEST_CASE(constant_depth_mismatch_posted_while_idle) {
  PluginHelm h(
      "Behavior = BHV_ConstantDepth\n{\n name = cd\n condition = GO = true\n depth = 20\n"
      " duration = no-time-limit\n depth_mismatch_var = DEPTH_DIFF\n}\n",
      depthDomain(false));
  BOOST_REQUIRE_MESSAGE(h.problems().empty(), h.problems().front());
  h.mail("NAV_DEPTH", 5.0);
  auto r = h.step();
  BOOST_CHECK(!r.decided);  // idle: no function
  BOOST_CHECK_EQUAL(lastPost(r, "DEPTH_DIFF"), "15");
  h.mail("NAV_DEPTH", 8.0);
  BOOST_CHECK_EQUAL(lastPost(h.step(), "DEPTH_DIFF"), "12");
  h.mail("GO", "true");
  h.mail("NAV_DEPTH", 9.0);
  r = h.step();
  BOOST_CHECK(r.decided);
  BOOST_CHECK_EQUAL(lastPost(r, "DEPTH_DIFF"), "11");
}
