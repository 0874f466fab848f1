// The shoreside handshake (users guide ch. 94), checked against what the original posts in the
// m2_berta logs: acks while a node's last ping is under 10 s old, the bridges once per node.
#include <boost/test/unit_test.hpp>

#include "PostingValues.h"
#include "ShoreBroker.h"

namespace {
const std::string kShoreInfo =
    "community=shoreside,hostip=localhost,port_db=9470,port_udp=9480,"
    "pshare_iroutes=localhost:9480,hostip_alts=,timewarp=10";

std::string ping(const std::string& name, const std::string& port, double time) {
  return "community=" + name + ",hostip=localhost,port_db=9471,port_udp=" + port +
         ",pshare_iroutes=localhost:" + port + ",timewarp=10,time=" + std::to_string(time) +
         ",key=0";
}

ShoreBrokerConfig config() {
  ShoreBrokerConfig c;
  c.bridges = {{"UP_LOITER_$N", "UP_LOITER"}, {"DEPLOY_ALL", "DEPLOY"}, {"DEPLOY_$V", "DEPLOY"}};
  c.qbridge_names = {"DEPLOY"};
  c.listed_bridge_srcs = {"UP_LOITER_$N"};
  c.time_warp = 10;
  return c;
}

}  // namespace

BOOST_AUTO_TEST_CASE(first_iteration_posts_the_qbridge_list_and_a_zero_count) {
  ShoreBroker b(config());
  Postings posts = b.iterate(10, 1);
  BOOST_TEST(valuesOf(posts, "UFSB_QBRIDGE_VARS") == std::vector<std::string>{"DEPLOY"});
  BOOST_REQUIRE(!posts.empty());
  BOOST_TEST(posts[1].var == "UFSB_NODE_COUNT");
  BOOST_TEST(posts[1].is_double);
  BOOST_TEST(posts[1].dval == 0.0);
}

BOOST_AUTO_TEST_CASE(pings_are_not_answered_without_the_shores_own_host_info) {
  ShoreBroker b(config());
  BOOST_TEST(!b.handlePing(ping("abe", "9481", 5), 5));
  BOOST_TEST(b.lastRejection().find("PHI_HOST_INFO") != std::string::npos);
  BOOST_TEST(b.nodes().empty());
  BOOST_TEST(b.pingsReceived() == 1u);
}

// Pings that come before the shore's own host information are handled when it comes, in the
// order they came: the first vehicle to ping is node 1 ($N), whichever ping follows.
BOOST_AUTO_TEST_CASE(early_pings_are_numbered_in_the_order_they_came) {
  ShoreBroker b(config());
  b.handlePing(ping("abe", "9481", 5), 5);
  b.handlePing(ping("ben", "9482", 5.5), 5.5);
  b.handlePing(ping("abe", "9481", 6), 6);  // again: keeps abe's place
  BOOST_TEST(b.nodes().empty());
  b.handleHostInfo(kShoreInfo);
  BOOST_REQUIRE_EQUAL(b.nodes().size(), 2u);
  BOOST_TEST(b.nodes()[0].name == "abe");
  BOOST_TEST(b.nodes()[0].index == 1u);
  BOOST_TEST(b.nodes()[1].name == "ben");
  BOOST_TEST(b.nodes()[1].index == 2u);
  BOOST_TEST(b.pingsReceived() == 3u);
}

BOOST_AUTO_TEST_CASE(a_new_node_gets_its_bridges_once_with_macros_expanded) {
  ShoreBroker b(config());
  b.handleHostInfo(kShoreInfo);
  b.iterate(10, 1);
  BOOST_TEST(b.handlePing(ping("abe", "9481", 10.5), 11));
  BOOST_TEST(b.handlePing(ping("ben", "9482", 11.0), 11));
  const std::vector<std::string> events = b.takeEvents();
  BOOST_TEST(events ==
             (std::vector<std::string>{"New node discovered: abe", "New node discovered: ben"}));
  Postings posts = b.iterate(11, 2);
  const std::vector<std::string> expected = {
      "cmd=output,src_name=UP_LOITER_1,dest_name=UP_LOITER,route=localhost:9481",
      "cmd=output,src_name=DEPLOY_ALL,dest_name=DEPLOY,route=localhost:9481",
      "cmd=output,src_name=DEPLOY_ABE,dest_name=DEPLOY,route=localhost:9481",
      "cmd=output,src_name=NODE_BROKER_ACK_ABE,dest_name=NODE_BROKER_ACK,route=localhost:9481",
      "cmd=output,src_name=UP_LOITER_2,dest_name=UP_LOITER,route=localhost:9482",
      "cmd=output,src_name=DEPLOY_ALL,dest_name=DEPLOY,route=localhost:9482",
      "cmd=output,src_name=DEPLOY_BEN,dest_name=DEPLOY,route=localhost:9482",
      "cmd=output,src_name=NODE_BROKER_ACK_BEN,dest_name=NODE_BROKER_ACK,route=localhost:9482"};
  BOOST_TEST(valuesOf(posts, "PSHARE_CMD") == expected);
  // Sorted; `bridge` sources listed as written too, as the original does.
  BOOST_TEST(valuesOf(posts, "UFSB_BRIDGE_VARS") ==
             std::vector<std::string>{"DEPLOY_ABE,DEPLOY_ALL,DEPLOY_BEN,NODE_BROKER_ACK_$V,"
                                      "NODE_BROKER_ACK_ABE,NODE_BROKER_ACK_BEN,UP_LOITER_$N,"
                                      "UP_LOITER_1,UP_LOITER_2"});
  BOOST_TEST(valuesOf(posts, "UFSB_NODE_COUNT").size() == 1u);
  BOOST_TEST(b.nodes()[1].index == 2u);

  // Later pings bring no new requests.
  b.handlePing(ping("abe", "9481", 20), 20);
  BOOST_TEST(valuesOf(b.iterate(20, 11), "PSHARE_CMD").empty());
}

BOOST_AUTO_TEST_CASE(acks_go_out_each_iteration_for_ten_seconds_after_a_ping) {
  ShoreBroker b(config());
  b.handleHostInfo(kShoreInfo);
  b.iterate(100, 1);
  b.handlePing(ping("abe", "9481", 100), 100);
  Postings posts = b.iterate(100.5, 4);
  const auto acks = valuesOf(posts, "NODE_BROKER_ACK_ABE");
  BOOST_REQUIRE_EQUAL(acks.size(), 1u);
  BOOST_TEST(acks[0] ==
             "community=shoreside,hostip=localhost,port_db=9470,port_udp=9480,"
             "pshare_iroutes=localhost:9480,timewarp=10,status=ok,key=0,id=3");
  BOOST_TEST(valuesOf(posts, "NODE_BROKER_VACK") == std::vector<std::string>{"abe"});
  BOOST_TEST(valuesOf(b.iterate(109.9, 5), "NODE_BROKER_ACK_ABE").size() == 1u);
  BOOST_TEST(valuesOf(b.iterate(110.0, 6), "NODE_BROKER_ACK_ABE").empty());
  BOOST_TEST(b.acksPosted() == 2u);
}

BOOST_AUTO_TEST_CASE(pings_with_another_warp_or_key_or_missing_parts_are_refused) {
  ShoreBrokerConfig c = config();
  c.keyword = "lemon";
  ShoreBroker b(c);
  b.handleHostInfo(kShoreInfo);
  std::string lemon = ping("abe", "9481", 1);
  lemon.replace(lemon.find("key=0"), 5, "key=lemon");
  std::string warp4 = lemon;
  warp4.replace(warp4.find("timewarp=10"), 11, "timewarp=4");
  BOOST_TEST(!b.handlePing(ping("abe", "9481", 1), 1));
  BOOST_TEST(b.lastRejection() == "Ping from abe rejected: keyword mismatch");
  BOOST_TEST(!b.handlePing(warp4, 1));
  BOOST_TEST(b.lastRejection().find("time warp 4") != std::string::npos);
  BOOST_TEST(!b.handlePing("community=abe,hostip=localhost,timewarp=10", 1));
  BOOST_TEST(b.nodes().empty());
  BOOST_TEST(b.handlePing(lemon, 1));
  const auto acks = valuesOf(b.iterate(1, 2), "NODE_BROKER_ACK_ABE");
  BOOST_REQUIRE_EQUAL(acks.size(), 1u);
  BOOST_TEST(acks[0].find("key=lemon") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(node_count_goes_out_on_change_and_every_thirty_seconds) {
  ShoreBroker b(config());
  b.handleHostInfo(kShoreInfo);
  b.iterate(0, 1);
  BOOST_TEST(valuesOf(b.iterate(10, 2), "UFSB_NODE_COUNT").empty());
  b.handlePing(ping("abe", "9481", 10), 10);
  unsigned counts = 0;
  for (int i = 0; i <= 40; ++i) {
    for (const Posting& p : b.iterate(11 + i, 3 + i)) {
      if (p.var != "UFSB_NODE_COUNT") continue;
      ++counts;
      BOOST_TEST(p.dval == 1.0);
    }
  }
  BOOST_TEST(counts == 2u);  // at 11 (change) and 41
}

BOOST_AUTO_TEST_CASE(shares_missing_from_two_pshare_summaries_are_asked_for_again) {
  ShoreBroker b(config());
  b.handleHostInfo(kShoreInfo);
  b.handleOutputSummary("");
  b.handlePing(ping("abe", "9481", 1), 1);
  BOOST_TEST(valuesOf(b.iterate(1, 1), "PSHARE_CMD").size() == 4u);
  // pShare took all but DEPLOY_ABE (it started after that request, say).
  const std::string partial =
      "DEPLOY_ALL->DEPLOY:localhost:9481, NODE_BROKER_ACK_ABE->NODE_BROKER_ACK:localhost:9481, "
      "UP_LOITER_1->UP_LOITER:localhost:9481";
  b.handleOutputSummary(partial);
  BOOST_TEST(valuesOf(b.iterate(2, 2), "PSHARE_CMD").empty());  // one summary: maybe late
  b.handleOutputSummary(partial);
  BOOST_TEST(valuesOf(b.iterate(3, 3), "PSHARE_CMD") ==
             std::vector<std::string>{
                 "cmd=output,src_name=DEPLOY_ABE,dest_name=DEPLOY,route=localhost:9481"});
  b.handleOutputSummary(partial + ", DEPLOY_ABE->DEPLOY:localhost:9481");
  b.handleOutputSummary(partial + ", DEPLOY_ABE->DEPLOY:localhost:9481");
  BOOST_TEST(valuesOf(b.iterate(4, 4), "PSHARE_CMD").empty());
}

BOOST_AUTO_TEST_CASE(try_vnode_routes_are_offered_this_shore_every_thirty_seconds) {
  ShoreBrokerConfig c = config();
  c.try_vnode_routes = {"192.168.4.24:9200"};
  ShoreBroker b(c);
  b.handleHostInfo(
      "community=shoreside,hostip=192.168.4.1,port_db=9000,port_udp=9200,"
      "pshare_iroutes=localhost:9200,hostip_alts=,timewarp=10");
  Postings posts = b.iterate(0, 1);
  BOOST_TEST(valuesOf(posts, "PSHARE_CMD") ==
             std::vector<std::string>{"cmd=output,src_name=TRY_SHORE_HOST,"
                                      "dest_name=TRY_SHORE_HOST,route=192.168.4.24:9200"});
  BOOST_TEST(valuesOf(posts, "TRY_SHORE_HOST") ==
             std::vector<std::string>{"pshare_route=192.168.4.1:9200"});
  BOOST_TEST(valuesOf(b.iterate(29, 2), "TRY_SHORE_HOST").empty());
  BOOST_TEST(valuesOf(b.iterate(30, 3), "TRY_SHORE_HOST").size() == 1u);
}

BOOST_AUTO_TEST_CASE(nodes_silent_for_twenty_seconds_are_stale) {
  ShoreBroker b(config());
  b.handleHostInfo(kShoreInfo);
  b.handlePing(ping("abe", "9481", 1), 1);
  b.handlePing(ping("ben", "9482", 15), 15);
  BOOST_TEST(b.staleNodes(20).empty());
  BOOST_TEST(b.staleNodes(22) == std::vector<std::string>{"abe"});
}
