// BHV_Shadow as a plugin (guide ch. 41): the contact's heading and speed, the SHADOW_CONTACT_*
// posts, and pwt_outer_dist.
#include <boost/test/unit_test.hpp>

#include "ContactScenario.h"

BOOST_AUTO_TEST_CASE(matches_the_contacts_heading_and_speed_within_range) {
  ContactScenario s(
      "Behavior = BHV_Shadow\n{\n name = shadow\n pwt = 100\n contact = ben\n"
      " pwt_outer_dist = 80\n}\n",
      {30, 40, 45, 1.5});
  HelmIterationResult r = s.step();
  BOOST_REQUIRE(r.decided);
  BOOST_CHECK_EQUAL(r.decision["course"], 45);
  BOOST_CHECK_CLOSE(r.decision["speed"], 1.5, 1e-6);
  BOOST_CHECK_EQUAL(lastPost(r, "SHADOW_CONTACT_HEADING"), "45");
  BOOST_CHECK_EQUAL(lastPost(r, "SHADOW_CONTACT_SPEED"), "1.5");
  BOOST_CHECK_EQUAL(lastPost(r, "SHADOW_CONTACT_X"), "30");
  BOOST_CHECK_EQUAL(lastPost(r, "SHADOW_CONTACT_RELEVANCE"), "1");
  s.cn = {300, 40, 45, 1.5};
  r = s.step();
  BOOST_CHECK_EQUAL(pwtOf(r, "shadow"), 0);
  BOOST_CHECK_EQUAL(lastPost(r, "SHADOW_CONTACT_RELEVANCE"), "0");
}
