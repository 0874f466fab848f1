#include <boost/test/unit_test.hpp>
#include <string>

#include "BehaviorTestHelm.h"

// The line runs from ownship along its heading for time_on_leg seconds at its speed; it is
// drawn while HSLINE=on (the viewer's action in Bravo and Kilo) and goes inactive after.
BOOST_AUTO_TEST_CASE(hsline_draws_heading_and_speed) {
  CleanHelm h(
      "Behavior = BHV_HSLine\n{\n name = hsline\n condition = HSLINE = on\n time_on_leg = 10\n"
      " visual_hints = edge_color = yellow\n}\n");
  h.mail("NAV_HEADING", 90.0);
  h.mail("NAV_SPEED", 2.0);
  auto r = h.stepAt(5, -3);
  BOOST_CHECK_EQUAL(lastPost(r, "VIEW_SEGLIST"), "");  // idle, nothing drawn yet
  h.mail("HSLINE", "on");
  r = h.stepAt(5, -3);
  BOOST_CHECK_EQUAL(lastPost(r, "VIEW_SEGLIST"),
                    "pts={5,-3:25,-3},label=alpha_hsline,edge_color=yellow");
  BOOST_CHECK(!r.decided);  // it never steers
  h.mail("NAV_HEADING", 180.0);
  h.mail("NAV_SPEED", 0.5);
  r = h.stepAt(5, -3);
  BOOST_CHECK_EQUAL(lastPost(r, "VIEW_SEGLIST"),
                    "pts={5,-3:5,-8},label=alpha_hsline,edge_color=yellow");
  h.mail("HSLINE", "off");
  r = h.stepAt(5, -3);
  BOOST_CHECK_EQUAL(lastPost(r, "VIEW_SEGLIST"),
                    "pts={5,-3:5,-8},label=alpha_hsline,active=false,edge_color=yellow");
}
