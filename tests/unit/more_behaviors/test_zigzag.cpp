#include <boost/test/unit_test.hpp>
#include <string>

#include "BehaviorTestHelm.h"

namespace {
std::string zigzag(const std::string& extra) {
  return "Behavior = BHV_ZigZag\n{\n name = zig\n condition = ZIGZAG = true\n speed = 2\n"
         " zig_angle = 45\n hdg_thresh = 2\n zigflag = ZIGS = $[ZIGS]\n"
         " zagflag = ZAGS = $[ZAGS]\n starflag = SIDE = star\n portflag = SIDE = port\n"
         " endflag = ZIGGING = false\n" +
         extra + "}\n";
}
}  // namespace

// Starboard first, zig_angle off the stem; a leg ends within hdg_thresh of its heading and
// the next goes the other way; two legs make a zag; max_zig_zags ends it.
BOOST_AUTO_TEST_CASE(zigzag_legs_and_flags) {
  CleanHelm h(zigzag(" stem_hdg = 0\n max_zig_zags = 1\n"));
  h.mail("ZIGZAG", "true");
  h.mail("NAV_HEADING", 0.0);
  h.mail("NAV_SPEED", 2.0);
  auto r = h.stepAt(0, 0);
  BOOST_CHECK_EQUAL(lastPost(r, "SIDE"), "star");
  BOOST_CHECK_CLOSE(r.decision.at("course"), 45, 1e-9);
  BOOST_CHECK_CLOSE(r.decision.at("speed"), 2, 1e-9);
  h.mail("NAV_HEADING", 30.0);
  r = h.stepAt(1, 2);
  BOOST_CHECK_CLOSE(r.decision.at("course"), 45, 1e-9);
  h.mail("NAV_HEADING", 43.5);
  r = h.stepAt(2, 4);
  BOOST_CHECK_EQUAL(lastPost(r, "ZIGS"), "1");
  BOOST_CHECK_EQUAL(lastPost(r, "SIDE"), "port");
  BOOST_CHECK_CLOSE(r.decision.at("course"), 315, 1e-9);
  h.mail("NAV_HEADING", 316.0);
  r = h.stepAt(3, 6);
  BOOST_CHECK_EQUAL(lastPost(r, "ZIGS"), "2");
  BOOST_CHECK_EQUAL(lastPost(r, "ZAGS"), "1");
  BOOST_CHECK_EQUAL(lastPost(r, "ZIGGING"), "false");
  BOOST_CHECK(!r.decided);
}

// stem_on_active takes the stem from the heading at activation; fierce zigging asks for
// zig_angle_fierce more; max_stem_odo ends the run after that far along the stem; the
// macros report it.
BOOST_AUTO_TEST_CASE(zigzag_stem_fierce_and_distance) {
  CleanHelm h(
      zigzag(" stem_on_active = true\n zig_first = port\n fierce_zigging = true\n"
             " zig_angle_fierce = 30\n max_stem_odo = 50\n endflag = ODO = $[STEM_ODO]\n"
             " visual_hints = draw_set_hdg = true\n"));
  h.mail("ZIGZAG", "true");
  h.mail("NAV_HEADING", 90.0);
  h.mail("NAV_SPEED", 2.0);
  auto r = h.stepAt(0, 0);
  BOOST_CHECK_CLOSE(r.decision.at("course"), 15, 1e-9);  // 90 - 45 - 30
  BOOST_CHECK_NE(lastPost(r, "VIEW_SEGLIST").find("label=alpha_zig_set"), std::string::npos);
  h.mail("NAV_HEADING", 60.0);
  r = h.stepAt(40, 30);
  BOOST_CHECK(r.decided);
  r = h.stepAt(51, 30);  // 51 m along the stem (east)
  BOOST_CHECK_EQUAL(lastPost(r, "ZIGGING"), "false");
  BOOST_CHECK_EQUAL(lastPost(r, "ODO"), "51");
  BOOST_CHECK(!r.decided);
}
