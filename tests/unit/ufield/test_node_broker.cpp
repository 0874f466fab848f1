// The vehicle-side handshake (users guide ch. 93) as the original runs it in the m2_berta logs:
// abe pings the shoreside pShare at localhost:9480, then bridges its variables there.
#include <boost/test/unit_test.hpp>

#include "NodeBroker.h"
#include "PostingValues.h"

namespace {
const std::string kHostInfo =
    "community=abe,hostip=localhost,port_db=9471,port_udp=9481,pshare_iroutes=localhost:9481,"
    "hostip_alts=,timewarp=10";
const std::string kAck =
    "community=shoreside,hostip=localhost,port_db=9470,port_udp=9480,"
    "pshare_iroutes=localhost:9480,timewarp=10,status=ok,key=0,id=5";

NodeBrokerConfig bertaConfig() {
  NodeBrokerConfig c;
  c.try_routes = {"pshare_route=localhost:9480"};
  c.bridges = {{"NODE_MESSAGE_LOCAL", "NODE_MESSAGE"},
               {"NODE_REPORT_LOCAL", "NODE_REPORT"},
               {"VIEW_SEGLIST", "VIEW_SEGLIST"},
               {"APPCAST", "APPCAST"},
               {"NODE_PSHARE_VARS", "NODE_PSHARE_VARS"}};
  c.time_warp = 10;
  return c;
}

}  // namespace

BOOST_AUTO_TEST_CASE(nothing_happens_before_the_host_information_is_complete) {
  NodeBroker b(bertaConfig());
  BOOST_TEST(b.iterate(100).empty());
  b.handleHostInfo("community=abe,hostip=localhost,timewarp=10");  // no pShare routes
  BOOST_TEST(b.hostInfoBad() == 1u);
  BOOST_TEST(b.iterate(101).empty());
}

BOOST_AUTO_TEST_CASE(ping_share_every_iteration_and_a_ping_every_five_seconds_until_acked) {
  NodeBroker b(bertaConfig());
  b.handleHostInfo(kHostInfo);
  const std::string share =
      "cmd=output,src_name=NODE_BROKER_PING_0,dest_name=NODE_BROKER_PING,route=localhost:9480";
  Postings first = b.iterate(100);
  BOOST_TEST(valuesOf(first, "PSHARE_CMD") == std::vector<std::string>{share});
  BOOST_TEST(valuesOf(first, "NODE_BROKER_PING_0").empty());  // pShare gets the route first

  Postings second = b.iterate(101);
  BOOST_TEST(valuesOf(second, "PSHARE_CMD") == std::vector<std::string>{share});
  const auto pings = valuesOf(second, "NODE_BROKER_PING_0");
  BOOST_REQUIRE_EQUAL(pings.size(), 1u);
  BOOST_TEST(pings[0] ==
             "community=abe,hostip=localhost,port_db=9471,port_udp=9481,"
             "pshare_iroutes=localhost:9481,timewarp=10,time=101.00,key=0");

  unsigned later_pings = 0;
  for (double t = 102; t <= 111; t += 1)
    later_pings += valuesOf(b.iterate(t), "NODE_BROKER_PING_0").size();
  BOOST_TEST(later_pings == 2u);  // at 106 and 111
  BOOST_TEST(b.tryHosts()[0].pings_sent == 3u);
}

BOOST_AUTO_TEST_CASE(a_valid_ack_brings_the_bridges_once_then_slow_pings) {
  NodeBroker b(bertaConfig());
  b.handleHostInfo(kHostInfo);
  b.iterate(100);
  b.iterate(101);
  BOOST_TEST(b.handleAck(kAck));
  Postings posts = b.iterate(102);
  BOOST_REQUIRE(!posts.empty());
  BOOST_TEST(posts[0].var == "NODE_PSHARE_VARS");
  BOOST_TEST(posts[0].sval == "NODE_MESSAGE,NODE_REPORT,VIEW_SEGLIST,APPCAST,NODE_PSHARE_VARS");
  const std::vector<std::string> expected = {
      "cmd=output,src_name=NODE_MESSAGE_LOCAL,dest_name=NODE_MESSAGE,route=localhost:9480",
      "cmd=output,src_name=NODE_REPORT_LOCAL,dest_name=NODE_REPORT,route=localhost:9480",
      "cmd=output,src_name=VIEW_SEGLIST,dest_name=VIEW_SEGLIST,route=localhost:9480",
      "cmd=output,src_name=APPCAST,dest_name=APPCAST,route=localhost:9480",
      "cmd=output,src_name=NODE_PSHARE_VARS,dest_name=NODE_PSHARE_VARS,route=localhost:9480"};
  BOOST_TEST(valuesOf(posts, "PSHARE_CMD") == expected);
  BOOST_TEST(b.tryHosts()[0].acks == 1u);
  BOOST_TEST(b.tryHosts()[0].shore_community == "shoreside");

  // Another ack from the same shore asks for nothing again; NODE_PSHARE_VARS every iteration.
  BOOST_TEST(b.handleAck(kAck));
  Postings next = b.iterate(103);
  BOOST_TEST(valuesOf(next, "PSHARE_CMD").empty());
  BOOST_TEST(valuesOf(next, "NODE_PSHARE_VARS").size() == 1u);

  // Connected: pings every 15 s (the last one was at 101).
  unsigned pings = 0;
  for (double t = 104; t <= 116; t += 1)
    pings += valuesOf(b.iterate(t), "NODE_BROKER_PING_0").size();
  BOOST_TEST(pings == 1u);  // at 116
}

BOOST_AUTO_TEST_CASE(acks_with_another_time_warp_or_key_are_bad) {
  NodeBrokerConfig c = bertaConfig();
  c.keyword = "lemon";
  NodeBroker b(c);
  b.handleHostInfo(kHostInfo);
  std::string lemon = kAck;
  lemon.replace(lemon.find("key=0"), 5, "key=lemon");
  std::string lemon_warp4 = lemon;
  lemon_warp4.replace(lemon_warp4.find("timewarp=10"), 11, "timewarp=4");
  BOOST_TEST(!b.handleAck(kAck));         // key 0, not lemon
  BOOST_TEST(!b.handleAck(lemon_warp4));  // the shore runs at another warp
  BOOST_TEST(b.badAcks() == 2u);
  BOOST_TEST(b.shores().empty());
  BOOST_TEST(b.handleAck(lemon));
  BOOST_TEST(b.shores().size() == 1u);
}

BOOST_AUTO_TEST_CASE(a_remote_shore_on_localhost_is_bridged_at_its_ip) {
  NodeBrokerConfig c = bertaConfig();
  c.try_routes = {"pshare_route=192.168.7.22:9200"};
  NodeBroker b(c);
  b.handleHostInfo(kHostInfo);
  b.handleAck(
      "community=shoreside,hostip=192.168.7.22,port_db=9000,port_udp=9200,"
      "pshare_iroutes=localhost:9200,timewarp=10,status=ok,key=0,id=1");
  const auto cmds = valuesOf(b.iterate(1), "PSHARE_CMD");
  BOOST_REQUIRE(!cmds.empty());
  BOOST_TEST(cmds.back() ==
             "cmd=output,src_name=NODE_PSHARE_VARS,dest_name=NODE_PSHARE_VARS,"
             "route=192.168.7.22:9200");
  BOOST_TEST(b.tryHosts()[0].acks == 1u);
}

BOOST_AUTO_TEST_CASE(try_shore_host_mail_adds_a_candidate_once) {
  NodeBroker b(bertaConfig());
  BOOST_TEST(b.addTryHost("pshare_route=10.0.0.9:9200"));
  BOOST_TEST(!b.addTryHost("pshare_route=10.0.0.9:9200"));
  BOOST_TEST(!b.addTryHost("pshare_route="));
  BOOST_TEST(b.tryHosts().size() == 2u);
  b.handleHostInfo(kHostInfo);
  const auto cmds = valuesOf(b.iterate(1), "PSHARE_CMD");
  BOOST_REQUIRE_EQUAL(cmds.size(), 2u);
  BOOST_TEST(cmds[1] ==
             "cmd=output,src_name=NODE_BROKER_PING_1,dest_name=NODE_BROKER_PING,"
             "route=10.0.0.9:9200");
}

BOOST_AUTO_TEST_CASE(host_info_changes_are_counted) {
  NodeBroker b(bertaConfig());
  b.handleHostInfo(kHostInfo);
  b.handleHostInfo(kHostInfo);
  BOOST_TEST(b.hostInfoChanges() == 1u);
  b.handleHostInfo(
      "community=abe,hostip=10.0.0.5,port_db=9471,port_udp=9481,pshare_iroutes=10.0.0.5:9481,"
      "timewarp=10");
  BOOST_TEST(b.hostInfoOk() == 3u);
  BOOST_TEST(b.hostInfoChanges() == 2u);
  BOOST_TEST(b.host().hostip == "10.0.0.5");
}
