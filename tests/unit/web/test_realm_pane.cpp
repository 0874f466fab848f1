// The realmcast pane (src/web/RealmPane): pRealm's mail in, the page's message and the
// realmcast requests out.
#include <boost/test/unit_test.hpp>

#include "RealmPane.h"

namespace {

RealmCast helmCast(const std::string& value) {
  return RealmCast{"gilda",
                   "pHelmIvP",
                   4,
                   {"pHelmIvP   gilda (4)", "", "Subscriptions", "Variable  Time  Value",
                    "DEPLOY    3.10  " + value}};
}

struct Pane {
  RealmPane pane{"pmv"};
  Pane() { pane.setHome("shoreside", 1000); }
};

}  // namespace

BOOST_FIXTURE_TEST_CASE(a_realmcast_of_the_chosen_channel_is_what_the_page_shows, Pane) {
  BOOST_TEST(pane.mail("REALMCAST_CHANNELS", "node=gilda#channels=MOOSDB_gilda,pHelmIvP,"));
  // The first node heard from is chosen, with its first channel.
  std::string j = pane.json();
  BOOST_TEST(j.find("\"node\":\"gilda\",\"channel\":\"MOOSDB_gilda\"") != std::string::npos, j);
  pane.select("gilda", "pHelmIvP");
  BOOST_TEST(pane.mail("REALMCAST", helmCast("true").serialize()));
  j = pane.json();
  BOOST_TEST(j.find("{\"name\":\"pHelmIvP\",\"count\":1}") != std::string::npos, j);
  BOOST_TEST(j.find("\"DEPLOY    3.10  true\"") != std::string::npos, j);
  BOOST_TEST(j.find("\"realmcast_show_masked\":true") != std::string::npos, j);
  // Mail it does not read is left to the viewer.
  BOOST_TEST(!pane.mail("NODE_REPORT", "NAME=gilda"));
}

BOOST_FIXTURE_TEST_CASE(requests_go_out_only_while_the_pane_is_shown, Pane) {
  pane.mail("REALMCAST_CHANNELS", "node=gilda#channels=pHelmIvP,");
  BOOST_TEST(pane.requests(false, 10).empty());
  auto posts = pane.requests(true, 10);
  BOOST_REQUIRE(posts.size() == 1u);
  BOOST_TEST(posts[0].var == "REALMCAST_REQ_GILDA");
  // realmcast_show_masked defaults to true: the guide's "virgin variables are excluded".
  BOOST_TEST(posts[0].value == "client=pmv,duration=5,mask,proc=pHelmIvP");
  BOOST_TEST(pane.setOption("realmcast_show_source", "toggle"));
  BOOST_TEST(pane.setOption("realmcast_show_masked", "false"));
  BOOST_TEST(!pane.setOption("realmcast_show_colors", "true"));
  posts = pane.requests(true, 10.5);
  BOOST_REQUIRE(posts.size() == 1u);
  BOOST_TEST(posts[0].value == "client=pmv,duration=5,nosrc,proc=pHelmIvP");
}

BOOST_FIXTURE_TEST_CASE(a_watch_cluster_shows_the_watchcasts_of_every_node, Pane) {
  std::string why;
  BOOST_TEST(pane.addCluster("key=mission_top, vars=DEPLOY:RETURN", why));
  pane.setFirstChannel("mission_top");  // realmcast_channel names the cluster
  pane.mail("WATCHCAST", WatchCast{"abe", "DEPLOY", "uPokeDB", "abe", 1003, "true"}.serialize());
  pane.mail("WATCHCAST", WatchCast{"ben", "RETURN", "pHelmIvP", "ben", 1004, "false"}.serialize());
  std::string j = pane.json();
  BOOST_TEST(j.find("{\"name\":\"mission_top\",\"cluster\":true}") != std::string::npos, j);
  BOOST_TEST(
      j.find("\"channels\":[{\"name\":\"DEPLOY\"},{\"name\":\"RETURN\"}]") != std::string::npos, j);
  BOOST_TEST(j.find("\"abe   true    -\"") != std::string::npos, j);
  BOOST_TEST(j.find("\"ben   -       false\"") != std::string::npos, j);
  auto posts = pane.requests(true, 1);
  BOOST_REQUIRE(posts.size() == 2u);
  BOOST_TEST(posts[1].var == "REALMCAST_REQ_ALL");
  BOOST_TEST(posts[1].value == "client=pmv,duration=5,mask,vars=DEPLOY:RETURN");
  // One variable of the cluster: its source, time and community per node.
  pane.select("mission_top", "DEPLOY");
  j = pane.json();
  BOOST_TEST(j.find("\"abe   uPokeDB  3.00   abe   true\"") != std::string::npos, j);
}
