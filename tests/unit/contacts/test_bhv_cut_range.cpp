// BHV_CutRange as a plugin (guide ch. 40): straight at the contact with no patience, the
// intercept with full patience, the priority rising with range (40.2), and pursuit given up
// beyond giveup_dist with its flags (40.3).
#include <boost/test/unit_test.hpp>

#include "ContactScenario.h"

namespace {

std::string cutRange(const std::string& extra) {
  return "Behavior = BHV_CutRange\n{\n name = cut\n pwt = 100\n contact = ben\n" + extra + "}\n";
}

}  // namespace

BOOST_AUTO_TEST_CASE(patience_zero_heads_at_the_contact_full_patience_intercepts) {
  ContactScenario now(cutRange(" patience = 0\n"), {100, 0, 0, 2});
  HelmIterationResult r = now.step();
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_SMALL(angle180(r.decision["course"] - 90), 6.0);
  BOOST_CHECK_CLOSE(r.decision["speed"], 4, 1e-6);
  // The contact goes north at 2 m/s: the fastest intercept at 4 m/s leads it by 30 degrees.
  ContactScenario lead(cutRange(" patience = 100\n time_on_leg = 120\n"), {100, 0, 0, 2});
  r = lead.step();
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_LT(r.decision["course"], 80);
  BOOST_CHECK_GT(r.decision["course"], 45);
  BOOST_CHECK_LT(lead.cpaOfDecision(r), 20);
}

BOOST_AUTO_TEST_CASE(priority_full_far_out_none_close_in_and_pursuit_given_up) {
  ContactScenario s(cutRange(" pwt_inner_dist = 20\n pwt_outer_dist = 100\n giveup_dist = 200\n"
                             " pursueflag = PURSUIT = true\n giveupflag = PURSUIT = false\n"),
                    {150, 0, 0, 1});
  BOOST_CHECK_CLOSE(pwtOf(s.step(), "cut"), 100, 1e-6);
  s.cn = {60, 0, 0, 1};
  BOOST_CHECK_CLOSE(pwtOf(s.step(), "cut"), 50, 1e-6);  // (60 - 20) / (100 - 20)
  s.cn = {10, 0, 0, 1};
  BOOST_CHECK_EQUAL(pwtOf(s.step(), "cut"), 0);
  s.cn = {250, 0, 0, 1};
  HelmIterationResult r = s.step();
  BOOST_CHECK_EQUAL(pwtOf(r, "cut"), 0);
  BOOST_CHECK_EQUAL(lastPost(r, "PURSUIT"), "false");
  s.cn = {150, 0, 0, 1};
  r = s.step();
  BOOST_CHECK_EQUAL(lastPost(r, "PURSUIT"), "true");
}
