#include <boost/test/unit_test.hpp>
#include <string>

#include "BehaviorTestHelm.h"

namespace {
// A periodic slow-down against a constant wish for 3 m/s of lower priority: while busy the
// decision is the period speed, while lazy the constant speed.
std::string periodic(const std::string& extra) {
  return "Behavior = BHV_PeriodicSpeed\n{\n name = ps\n pwt = 200\n condition = GO = true\n"
         " period_busy = 3\n period_lazy = 5\n period_speed = 1.5\n peakwidth = 0.5\n"
         " basewidth = 1\n" +
         extra +
         "}\n"
         "Behavior = BHV_ConstantSpeed\n{\n name = cs\n speed = 3\n basewidth = 4\n"
         " duration = no-time-limit\n}\n"
         "Behavior = BHV_ConstantHeading\n{\n name = ch\n heading = 0\n"
         " duration = no-time-limit\n}\n";
}
}  // namespace

// Lazy first (the default), busy for period_busy, lazy for period_lazy, counting the busy
// spells from zero; the pending times post whole seconds, then fractions below one.
BOOST_AUTO_TEST_CASE(periodic_speed_alternates_lazy_and_busy) {
  CleanHelm h(periodic(""));
  h.mail("GO", "true");
  auto r = h.step();  // t=1: the lazy spell starts
  BOOST_CHECK_EQUAL(lastPost(r, "PS_BUSY_COUNT"), "0");
  BOOST_CHECK_EQUAL(lastPost(r, "PS_PENDING_BUSY"), "5");
  BOOST_CHECK_EQUAL(lastPost(r, "PS_PENDING_LAZY"), "0");
  BOOST_CHECK_CLOSE(r.decision.at("speed"), 3, 1e-9);
  for (int i = 0; i < 4; ++i) r = h.step();  // t=5
  BOOST_CHECK_EQUAL(lastPost(r, "PS_PENDING_BUSY"), "1");
  BOOST_CHECK_CLOSE(r.decision.at("speed"), 3, 1e-9);
  r = h.step(0.75);  // t=5.75
  BOOST_CHECK_EQUAL(lastPost(r, "PS_PENDING_BUSY"), "0.25");
  r = h.step(0.25);  // t=6: busy
  BOOST_CHECK_EQUAL(lastPost(r, "PS_BUSY_COUNT"), "1");
  BOOST_CHECK_EQUAL(lastPost(r, "PS_PENDING_BUSY"), "0");
  BOOST_CHECK_EQUAL(lastPost(r, "PS_PENDING_LAZY"), "3");
  BOOST_CHECK_CLOSE(r.decision.at("speed"), 1.5, 1e-9);
  for (int i = 0; i < 3; ++i) r = h.step();  // t=9: lazy again
  BOOST_CHECK_CLOSE(r.decision.at("speed"), 3, 1e-9);
  BOOST_CHECK_EQUAL(lastPost(r, "PS_PENDING_BUSY"), "5");
  for (int i = 0; i < 5; ++i) r = h.step();  // t=14: the second busy spell
  BOOST_CHECK_EQUAL(lastPost(r, "PS_BUSY_COUNT"), "2");
  BOOST_CHECK_CLOSE(r.decision.at("speed"), 1.5, 1e-9);
}

// reset_upon_running (default true): each return to running starts lazy again with fresh
// timers. With it false, the spells run on from helm engagement while idle.
BOOST_AUTO_TEST_CASE(periodic_speed_reset_upon_running) {
  CleanHelm reset(periodic(""));
  CleanHelm keep(periodic(" reset_upon_running = false\n"));
  for (PluginHelm* h : {static_cast<PluginHelm*>(&reset), static_cast<PluginHelm*>(&keep)}) {
    h->mail("GO", "true");
    h->step();  // t=1
    h->mail("GO", "false");
    for (int i = 0; i < 5; ++i) h->step();  // idle until t=6
    h->mail("GO", "true");
  }
  auto r = reset.step();  // t=7: lazy from t=7 (to t=12)
  BOOST_CHECK_CLOSE(r.decision.at("speed"), 3, 1e-9);
  for (int i = 0; i < 4; ++i) r = reset.step();
  BOOST_CHECK_CLOSE(r.decision.at("speed"), 3, 1e-9);
  r = reset.step();
  BOOST_CHECK_CLOSE(r.decision.at("speed"), 1.5, 1e-9);
  r = keep.step();  // t=7: busy since t=6
  BOOST_CHECK_CLOSE(r.decision.at("speed"), 1.5, 1e-9);
  BOOST_CHECK_EQUAL(lastPost(r, "PS_PENDING_LAZY"), "2");
}

BOOST_AUTO_TEST_CASE(periodic_speed_initially_busy_and_its_function) {
  CleanHelm h(periodic(" initially_busy = true\n"));
  h.mail("GO", "true");
  const auto r = h.step();
  BOOST_CHECK_EQUAL(lastPost(r, "PS_BUSY_COUNT"), "1");
  BOOST_CHECK_CLOSE(r.decision.at("speed"), 1.5, 1e-9);

  // The function: a ZAIC peak over speed alone, summit delta 25 by default.
  LoneBehavior ps("BHV_PeriodicSpeed", courseSpeedDomain(),
                  {{"initially_busy", "true"},
                   {"period_busy", "10"},
                   {"period_speed", "2"},
                   {"peakwidth", "0.5"},
                   {"basewidth", "1"}});
  const auto f = ps.run();
  BOOST_REQUIRE(f);
  BOOST_REQUIRE_EQUAL(f->getDim(), 1);
  BOOST_CHECK_EQUAL(f->getVarName(0), "speed");
  double v = 0;
  BOOST_REQUIRE(f->evalPoint({2}, v));
  BOOST_CHECK_CLOSE(v, 100, 1e-6);
  BOOST_REQUIRE(f->evalPoint({2.5}, v));
  BOOST_CHECK_CLOSE(v, 75, 1e-6);
  BOOST_REQUIRE(f->evalPoint({3.5}, v));
  BOOST_CHECK_SMALL(v, 1e-6);
}
