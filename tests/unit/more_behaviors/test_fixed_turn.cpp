#include <boost/test/unit_test.hpp>
#include <string>

#include "BehaviorTestHelm.h"
#include "TurnProgress.h"
#include "TurnSchedule.h"

BOOST_AUTO_TEST_CASE(turn_schedule_specs_and_defaults) {
  TurnSchedule s;
  std::string why;
  BOOST_REQUIRE(s.addSpec("spd=2.5, mhdg=20, fix=360, turn=star, timeout=60", why));
  BOOST_REQUIRE(s.addSpec("fix=180, turn=port, flag=STAGE=complete", why));
  BOOST_CHECK(!s.addSpec("spd=-1", why));
  BOOST_CHECK_EQUAL(why, "spd expects a non-negative number");
  BOOST_CHECK(!s.addSpec("turn=left", why));
  BOOST_CHECK(!s.addSpec("wobble=3", why));
  BOOST_CHECK_EQUAL(why, "unknown turn element 'wobble'");
  s.setRepeat(1);
  TurnDefaults d;  // the guide's: fix 0, mod_hdg 20, port, 1 m/s, no timeout
  d.mod_hdg = 15;
  const auto a = s.next(d);
  BOOST_REQUIRE(a);
  BOOST_CHECK(!a->port);
  BOOST_CHECK_EQUAL(a->speed, 2.5);
  BOOST_CHECK_EQUAL(a->timeout, 60);
  const auto b = s.next(d);
  BOOST_REQUIRE(b);
  BOOST_CHECK(b->port);
  BOOST_CHECK_EQUAL(b->mod_hdg, 15);  // from the defaults
  BOOST_CHECK_EQUAL(b->speed, 1);
  BOOST_REQUIRE_EQUAL(b->flags.size(), 1u);
  BOOST_CHECK_EQUAL(b->flags[0].var, "STAGE");
  BOOST_CHECK(s.next(d) && s.next(d));  // schedule_repeat = 1: a second pass
  BOOST_CHECK(!s.next(d));
}

// Degrees turned count in the turn's direction, past 360, a swing back against them; the
// radius is the distance sailed over the angle in radians.
BOOST_AUTO_TEST_CASE(turn_progress) {
  TurnProgress star(false);
  for (double h : {350.0, 20.0, 110.0, 200.0, 290.0, 20.0, 10.0}) star.update(h);
  BOOST_CHECK_CLOSE(star.degrees(), 380, 1e-9);
  TurnProgress port(true);
  port.update(90, 0, 0);
  port.update(0, 10, 10);
  BOOST_CHECK_CLOSE(port.degrees(), 90, 1e-9);
  BOOST_REQUIRE(port.radius());
  BOOST_CHECK_CLOSE(*port.radius(), 14.142135623730951 / (3.14159265358979 / 2), 1e-6);
}

namespace {
const std::string kTurns =
    "Behavior = BHV_FixedTurn\n{\n name = ft\n condition = TURN = true\n perpetual = true\n"
    " endflag = TURN = false\n radius_rep_var = TURN_RADIUS\n"
    " turn_spec = spd=2.5, mhdg=20, fix=90, turn=star\n"
    " turn_spec = fix=45, turn=port, timeout=3, flag=STAGE=complete\n}\n";
}

// Guide Algorithm 2: mod_hdg beyond the present heading each iteration until `fix` degrees
// are turned; then the endflags (here TURN = false, which idles it) and no function. The
// next spell of running runs the next turn, with the default speed, ended by its timeout.
BOOST_AUTO_TEST_CASE(fixed_turn_runs_its_schedule) {
  CleanHelm h(kTurns);
  h.mail("TURN", "true");
  h.mail("NAV_HEADING", 0.0);
  auto r = h.stepAt(0, 0);
  BOOST_CHECK_CLOSE(r.decision.at("course"), 20, 1e-9);
  BOOST_CHECK_CLOSE(r.decision.at("speed"), 2.5, 1e-9);
  for (double heading : {25.0, 50.0, 75.0}) {
    h.mail("NAV_HEADING", heading);
    r = h.stepAt(heading / 10, heading / 20);
    BOOST_CHECK_CLOSE(r.decision.at("course"), heading + 20, 1e-9);
  }
  h.mail("NAV_HEADING", 91.0);
  r = h.stepAt(9, 5);
  BOOST_CHECK_EQUAL(lastPost(r, "TURN"), "false");
  BOOST_CHECK(!lastPost(r, "TURN_RADIUS").empty());
  BOOST_CHECK(!r.decided);

  h.mail("TURN", "true");
  r = h.stepAt(9, 5);  // the port turn: 20 degrees to port of 91
  BOOST_CHECK_CLOSE(r.decision.at("course"), 71, 1e-9);
  BOOST_CHECK_CLOSE(r.decision.at("speed"), 1, 1e-9);
  for (int i = 0; i < 3; ++i) r = h.stepAt(9, 5);  // never turning: timeout after 3 s
  BOOST_CHECK(r.decided);
  r = h.stepAt(9, 5);
  BOOST_CHECK_EQUAL(lastPost(r, "STAGE"), "complete");
  BOOST_CHECK_EQUAL(lastPost(r, "TURN"), "false");

  h.mail("TURN", "true");
  r = h.stepAt(9, 5);
  BOOST_CHECK_NE(lastPost(r, "BHV_WARNING").find("turn schedule is done"), std::string::npos);
  BOOST_CHECK(!r.decided);
}

BOOST_AUTO_TEST_CASE(fixed_turn_bad_spec) {
  PluginHelm bad("Behavior = BHV_FixedTurn\n{\n turn_spec = spd=2, turn=sideways\n}\n");
  BOOST_REQUIRE_EQUAL(bad.problems().size(), 1u);
  BOOST_CHECK_EQUAL(bad.problems()[0],
                    "test.bhv: Line 3: turn_spec = spd=2, turn=sideways (turn expects port or star)");
}
