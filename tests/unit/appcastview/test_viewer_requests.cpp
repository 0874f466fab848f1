#include <boost/test/unit_test.hpp>

#include "ViewerRequests.h"

namespace {
std::vector<RequestPost> both(const std::string& value) {
  return {{"APPCAST_REQ", value}, {"APPCAST_REQ_ALL", value}};
}
}  // namespace

BOOST_AUTO_TEST_CASE(start_up_and_new_nodes_ask_every_app_once) {
  ViewerRequests r("uMAC_220", "shoreside");
  BOOST_TEST(r.startUp() == both("node=all,app=all,duration=3.0,key=uMAC_220:all,thresh=any"));
  BOOST_TEST(r.newNode("henry") ==
             std::vector<RequestPost>({{"APPCAST_REQ_HENRY",
                                        "node=henry,app=all,duration=3.0,key=uMAC_220:all,"
                                        "thresh=any"}}));
  // The viewer's own community is reached without a bridge.
  BOOST_TEST(r.newNode("shoreside").front().var == "APPCAST_REQ");
}

BOOST_AUTO_TEST_CASE(events_mode_asks_the_selected_app_always_the_rest_on_run_warnings) {
  ViewerRequests r("uMAC_220", "shoreside");
  std::vector<RequestPost> expected =
      both("node=all,app=all,duration=3.0,key=uMAC_220:app,thresh=run_warning");
  BOOST_TEST(r.periodic(RefreshMode::Events, "", "", 10.0) == expected);
  BOOST_TEST(r.periodic(RefreshMode::Events, "", "", 10.5).empty());  // once a second
  expected.push_back(
      {"APPCAST_REQ_GILDA", "node=gilda,app=pHelmIvP,duration=3.0,key=uMAC_220:sel,thresh=any"});
  BOOST_TEST(r.periodic(RefreshMode::Events, "gilda", "pHelmIvP", 11.0) == expected);
}

BOOST_AUTO_TEST_CASE(streaming_asks_everyone_always_paused_asks_nobody) {
  ViewerRequests r("uMAC_7", "alpha");
  BOOST_TEST(r.periodic(RefreshMode::Streaming, "alpha", "pHelmIvP", 1.0) ==
             both("node=all,app=all,duration=3.0,key=uMAC_7:app,thresh=any"));
  BOOST_TEST(r.periodic(RefreshMode::Paused, "alpha", "pHelmIvP", 5.0).empty());
}
