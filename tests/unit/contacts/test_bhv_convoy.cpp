// BHV_ConvoyV21 and BHV_Convoy as plugins (guide ch. 43): the follower drives to the lead's
// aft marker at the policy's speed, posts its markers, policy and recap, and a policy out of
// order is refused at start-up and in an update.
#include <boost/test/unit_test.hpp>

#include "ContactScenario.h"

namespace {

std::string convoy(const std::string& type = "BHV_ConvoyV21", const std::string& extra = "") {
  return "Behavior = " + type +
         "\n{\n name = convoy\n pwt = 100\n contact = deb\n updates = CONVOY_UPDATES\n"
         " inter_mark_range = 10\n tail_length_max = 40\n full_stop_convoy_range = 5\n"
         " slower_convoy_range = 20\n faster_convoy_range = 40\n full_lag_convoy_range = 60\n"
         " lag_speed_delta = 1\n marker_flag = MARKER_HIT = $[TAIL_CNT]\n" +
         extra + "}\n";
}

}  // namespace

BOOST_AUTO_TEST_CASE(follows_the_leads_markers_at_the_policy_speed) {
  for (const char* type : {"BHV_ConvoyV21", "BHV_Convoy"}) {
    ContactScenario s(convoy(type), {0, 0, 90, 1});
    s.contact = "deb";
    s.os = {-30, -10, 90, 1};
    HelmIterationResult r;
    std::vector<std::string> markers;
    // The lead drives east at 1 m/s; ownship, standing still here, watches the tail grow.
    for (int i = 0; i < 30; ++i) {
      s.cn.x = i;
      r = s.step(1);
      for (const auto& p : postsOf(r, "VIEW_POINT")) markers.push_back(p);
    }
    BOOST_REQUIRE(r.decided);
    BOOST_TEST_CONTEXT(type) {
      // Aft marker at (0,0) ... 30 m of tail plus 31.6 m to it: far (40..60], speeding up.
      BOOST_CHECK_GT(r.decision["speed"], 1);
      BOOST_CHECK_EQUAL(r.decision["course"], std::round(relAng(-30, -10, 0, 0)));
      // Markers every 10 m, labelled <follower>_<leader>_<index>; the aft one white.
      BOOST_CHECK(std::find(markers.begin(), markers.end(),
                            "x=0,y=0,label=abe_deb_0,vertex_color=white,vertex_size=4") !=
                  markers.end());
      BOOST_CHECK(std::find(markers.begin(), markers.end(),
                            "x=11,y=0,label=abe_deb_1,vertex_color=blue,vertex_size=4") !=
                  markers.end());
      BOOST_CHECK(lastPost(r, "CONVOY_SPD_POLICY").empty());  // posted once, at the start
    }
  }
}

BOOST_AUTO_TEST_CASE(reaching_the_aft_marker_drops_it_and_posts_the_recap) {
  ContactScenario s(convoy(), {0, 0, 90, 1});
  s.contact = "deb";
  HelmIterationResult r = s.step(1);
  BOOST_CHECK(!lastPost(r, "CONVOY_SPD_POLICY").empty());
  for (int i = 1; i <= 25; ++i) {
    s.cn.x = i;
    s.step(1);
  }
  s.os = {1, 1, 90, 1};  // within the capture radius of the aft marker at (0,0)
  r = s.step(1);
  BOOST_CHECK(!lastPost(r, "MARKER_HIT").empty());
  const std::string recap = lastPost(r, "CONVOY_RECAP");
  BOOST_CHECK(recap.find("vname=deb") != std::string::npos);
  BOOST_CHECK(recap.find("cmode=") != std::string::npos);
  BOOST_CHECK(!lastPost(r, "VIEW_POINT", "active=false").empty());
}

BOOST_AUTO_TEST_CASE(a_policy_out_of_order_is_refused) {
  PluginHelm bad(convoy("BHV_ConvoyV21", " slower_convoy_range = 50\n"), courseSpeedDomain(),
                 "abe");
  BOOST_REQUIRE_EQUAL(bad.problems().size(), 1u);
  BOOST_CHECK(bad.problems()[0].find("convoy speed policy") != std::string::npos);
  ContactScenario s(convoy(), {0, 0, 90, 1});
  s.contact = "deb";
  s.step();
  s.helm.mail("CONVOY_UPDATES", "faster_convoy_range = 10");
  const HelmIterationResult r = s.step();
  BOOST_CHECK(lastPost(r, "BHV_WARNING").find("Convoy policy update rejected") !=
              std::string::npos);
}
