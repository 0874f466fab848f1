// A realmcast viewer's model (src/appcastview): the tree of pRealm's channels, realmcasts and
// watchcasts, the watch clusters, the requests, and the watch cluster tables.
#include <boost/test/unit_test.hpp>

#include "RealmCastTree.h"
#include "RealmRequests.h"
#include "WatchClusterReport.h"

namespace {

WatchCast watch(const std::string& node, const std::string& var, const std::string& value,
                double time = 1000) {
  return WatchCast{node, var, "pHelmIvP", node, time, value};
}

}  // namespace

BOOST_AUTO_TEST_CASE(channels_and_realmcasts_make_the_nodes_and_their_channels) {
  RealmCastTree tree;
  BOOST_TEST(tree.addChannels("node=abe#channels=MOOSDB_abe,pHelmIvP,pRealm,") == "abe");
  RealmCast cast{"ben", "pNodeReporter", 3, {"pNodeReporter   ben (3)"}};
  BOOST_TEST(tree.add(cast) == "ben");
  BOOST_TEST(tree.add(cast) == "ben");
  BOOST_REQUIRE(tree.nodes().size() == 2u);
  BOOST_TEST(tree.nodes()[0].name == "abe");
  BOOST_TEST(tree.nodes()[0].channels.size() == 3u);
  BOOST_TEST(tree.nodes()[0].channels[1].name == "pHelmIvP");
  const RealmCastTree::Channel* c = tree.channel("ben", "pNodeReporter");
  BOOST_REQUIRE(c);
  BOOST_TEST(c->received == 2u);
  BOOST_TEST(c->latest->lines[0] == "pNodeReporter   ben (3)");
  BOOST_TEST(tree.addChannels("channels=a,b") == "");
  BOOST_TEST(tree.addChannels("node=#1#channels=pRealm,") == "#1");
}

BOOST_AUTO_TEST_CASE(watch_cluster_lines_with_one_key_add_up_as_in_the_berta_mission) {
  RealmCastTree tree;
  std::string why;
  BOOST_TEST(tree.addCluster("key=mission_top, vars=DEPLOY:RETURN", why));
  BOOST_TEST(tree.addCluster("key=mission_top, vars=STATION_KEEP:LOITER:AVOID", why));
  BOOST_TEST(tree.addCluster("key=basic, vars=MISSION_HASH", why));
  BOOST_TEST(!tree.addCluster("vars=DEPLOY", why));
  BOOST_TEST(!why.empty());
  BOOST_REQUIRE(tree.clusters().size() == 2u);
  const WatchCluster* c = tree.cluster("mission_top");
  BOOST_REQUIRE(c);
  BOOST_TEST(
      c->vars == (std::vector<std::string>{"DEPLOY", "RETURN", "STATION_KEEP", "LOITER", "AVOID"}),
      boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(a_channel_request_carries_the_format_and_goes_to_its_node) {
  RealmRequests r("pmv", "shoreside");
  RealmCastFormat f;
  f.show_source = false;
  f.show_community = false;
  BOOST_TEST(r.value(f, "pHelmIvP", {}) == "client=pmv,duration=5,nosrc,nocomm,proc=pHelmIvP");
  f = RealmCastFormat{};
  f.mask = f.wrap = f.trunc = f.utc = true;
  f.show_subscriptions = false;
  BOOST_TEST(r.value(f, "", {"DEPLOY", "RETURN"}) ==
             "client=pmv,duration=5,nosub,mask,wrap,trunc,utc,vars=DEPLOY:RETURN");

  const RealmCastFormat plain;
  auto own = r.due(plain, "shoreside", "pRealm", {}, 100);
  BOOST_REQUIRE(own.size() == 1u);
  BOOST_TEST(own[0].var == "REALMCAST_REQ");
  auto remote = r.due(plain, "gilda", "pHelmIvP", {}, 100.1);
  BOOST_REQUIRE(remote.size() == 1u);
  BOOST_TEST(remote[0].var == "REALMCAST_REQ_GILDA");
  BOOST_TEST(remote[0].value == "client=pmv,duration=5,proc=pHelmIvP");
  // The same again is renewed only after kPeriod, well within the duration.
  BOOST_TEST(r.due(plain, "gilda", "pHelmIvP", {}, 101).empty());
  BOOST_TEST(r.due(plain, "gilda", "pHelmIvP", {}, 100.1 + RealmRequests::kPeriod).size() == 1u);
  BOOST_TEST(RealmRequests::kPeriod < RealmRequests::kDuration);
  // A format change is asked for at once.
  RealmCastFormat nosrc;
  nosrc.show_source = false;
  BOOST_TEST(r.due(nosrc, "gilda", "pHelmIvP", {}, 102.2).size() == 1u);
  // Nothing chosen, nothing asked.
  BOOST_TEST(r.due(plain, "gilda", "", {}, 200).empty());
}

BOOST_AUTO_TEST_CASE(a_watch_request_goes_to_every_node) {
  RealmRequests r("pmv", "shoreside");
  auto posts = r.due(RealmCastFormat{}, "", "", {"DEPLOY", "RETURN"}, 10);
  BOOST_REQUIRE(posts.size() == 2u);
  BOOST_TEST(posts[0].var == "REALMCAST_REQ");
  BOOST_TEST(posts[1].var == "REALMCAST_REQ_ALL");
  BOOST_TEST(posts[1].value == "client=pmv,duration=5,vars=DEPLOY:RETURN");
}

BOOST_AUTO_TEST_CASE(the_cluster_table_has_a_row_per_node_and_a_column_per_variable) {
  RealmCastTree tree;
  std::string why;
  tree.addCluster("key=mission_top, vars=DEPLOY:RETURN", why);
  tree.add(watch("abe", "DEPLOY", "true"));
  tree.add(watch("ben", "RETURN", "false", 1012.5));
  const std::vector<std::string> all =
      watchClusterLines(tree, *tree.cluster("mission_top"), "", {false, 1000});
  BOOST_REQUIRE(all.size() == 7u);
  BOOST_TEST(all[0] == "mission_top");
  BOOST_TEST(all[3] == "Node  DEPLOY  RETURN");
  BOOST_TEST(all[5] == "abe   true    -");
  BOOST_TEST(all[6] == "ben   -       false");
  // One variable: its source, time (since the viewer started) and community per node.
  const std::vector<std::string> one =
      watchClusterLines(tree, *tree.cluster("mission_top"), "RETURN", {false, 1000});
  BOOST_TEST(one[0] == "mission_top: RETURN");
  BOOST_TEST(one[3] == "Node  Source    Time   Comm  RETURN");
  BOOST_TEST(one[5] == "abe   -         never  -     -");
  BOOST_TEST(one[6] == "ben   pHelmIvP  12.50  ben   false");
  const std::vector<std::string> utc =
      watchClusterLines(tree, *tree.cluster("mission_top"), "RETURN", {true, 1000});
  BOOST_TEST(utc[6] == "ben   pHelmIvP  1012.50  ben   false");
}
