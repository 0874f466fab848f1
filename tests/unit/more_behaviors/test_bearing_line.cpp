#include <boost/test/unit_test.hpp>
#include <string>

#include "BehaviorTestHelm.h"

namespace {
// Listing 19.1's behavior, run on a condition.
const std::string kBearingLine =
    "Behavior = BHV_BearingLine\n{\n name = bng-line\n condition = GO = true\n"
    " updates = BEARING_POINT\n line_pct = 50\n bearing_point = 100,-100\n show_pt = true\n}\n";
}  // namespace

// The posts as the original's Echo log has them: before the first run only "active=false",
// then the line from ownship half way to the point and the point labelled with its rounded
// coordinates; an update moves the line's end; idle again, the last line goes inactive.
BOOST_AUTO_TEST_CASE(bearing_line_posts_the_originals_text) {
  CleanHelm h(kBearingLine);
  auto r = h.stepAt(0, -10);
  BOOST_CHECK_EQUAL(lastPost(r, "VIEW_SEGLIST"), "active=false");
  BOOST_CHECK_EQUAL(lastPost(r, "VIEW_POINT"), "x=100,y=-100,active=false,label=100,-100");
  h.mail("GO", "true");
  r = h.stepAt(0, -10);
  BOOST_CHECK_EQUAL(lastPost(r, "VIEW_SEGLIST"), "pts={0,-10:50,-55},label=alpha_bng-line");
  BOOST_CHECK_EQUAL(lastPost(r, "VIEW_POINT"), "x=100,y=-100,label=100,-100");
  // Running, never active: it produces no function, so the helm has nothing to do.
  BOOST_CHECK(!r.decided);
  BOOST_CHECK_EQUAL(lastPost(r, "IVPHELM_BHV_RUNNING"), "bng-line");
  h.mail("BEARING_POINT", "line_pct=100 # bearing_point=126.96,-44.715");
  r = h.stepAt(2.84, -15.62);
  BOOST_CHECK_EQUAL(lastPost(r, "VIEW_SEGLIST"), "pts={2.8,-15.6:127,-44.7},label=alpha_bng-line");
  BOOST_CHECK_EQUAL(lastPost(r, "VIEW_POINT"), "x=126.96,y=-44.72,label=127,-45");
  h.mail("GO", "false");
  r = h.stepAt(3, -16);
  BOOST_CHECK_EQUAL(lastPost(r, "VIEW_SEGLIST"),
                    "pts={2.8,-15.6:127,-44.7},active=false,label=alpha_bng-line");
  BOOST_CHECK_EQUAL(lastPost(r, "VIEW_POINT"), "x=126.96,y=-44.72,active=false,label=127,-45");
}

BOOST_AUTO_TEST_CASE(bearing_line_hidden_point_and_bad_parameters) {
  CleanHelm h(
      "Behavior = BHV_BearingLine\n{\n name = b\n bearing_point = 10,0\n show_pt = false\n"
      " line_pct = 0\n}\n");
  const auto r = h.stepAt(0, 0);
  BOOST_CHECK_EQUAL(lastPost(r, "VIEW_POINT"), "x=10,y=0,active=false,label=10,0");
  BOOST_CHECK_EQUAL(lastPost(r, "VIEW_SEGLIST"), "pts={0,0:0,0},label=alpha_b");
  PluginHelm bad("Behavior = BHV_BearingLine\n{\n line_pct = 150\n bearing_point = x\n}\n");
  BOOST_REQUIRE_EQUAL(bad.problems().size(), 1u);
  BOOST_CHECK_EQUAL(bad.problems()[0],
                    "test.bhv: Line 3: line_pct = 150 (expected a percentage in [0, 100])");
}
