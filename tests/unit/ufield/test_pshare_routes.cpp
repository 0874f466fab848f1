// pShare route strings the brokers write and read (essentials.md §5.4, §5.7).
#include <boost/test/unit_test.hpp>

#include "PShareOutputSummary.h"
#include "PShareRoutes.h"

BOOST_AUTO_TEST_CASE(input_summary_becomes_an_ampersand_route_list) {
  BOOST_TEST(iroutesFromInputSummary("localhost:9480") == "localhost:9480");
  BOOST_TEST(iroutesFromInputSummary("localhost:9200,224.1.1.11:24468:multicast_8") ==
             "localhost:9200&multicast_8");
  BOOST_TEST(iroutesFromInputSummary("") == "");
}

BOOST_AUTO_TEST_CASE(a_peer_on_localhost_is_reached_at_its_host_ip) {
  BOOST_TEST(routesTowardPeer("localhost:9301", "10.0.0.5") == "10.0.0.5:9301");
  BOOST_TEST(routesTowardPeer("localhost:9301&multicast_8", "10.0.0.5") ==
             "10.0.0.5:9301&multicast_8");
  // One machine: the loopback route stays as it is (the m2_berta logs).
  BOOST_TEST(routesTowardPeer("localhost:9481", "localhost") == "localhost:9481");
  BOOST_TEST(routesTowardPeer("192.168.1.22:9200", "10.0.0.5") == "192.168.1.22:9200");
}

BOOST_AUTO_TEST_CASE(share_command_matches_the_logged_string) {
  BOOST_TEST(pshareOutputCommand("NODE_BROKER_PING_0", "NODE_BROKER_PING", "localhost:9480") ==
             "cmd=output,src_name=NODE_BROKER_PING_0,dest_name=NODE_BROKER_PING,"
             "route=localhost:9480");
}

BOOST_AUTO_TEST_CASE(first_route_port_skips_multicast) {
  BOOST_TEST(firstRoutePort("localhost:9480") == "9480");
  BOOST_TEST(firstRoutePort("multicast_8&10.0.0.5:9301") == "9301");
  BOOST_TEST(firstRoutePort("multicast_8") == "");
}

BOOST_AUTO_TEST_CASE(output_summary_lists_every_route_of_a_share) {
  PShareOutputSummary s;
  s.parse(
      "APPCAST_REQ_ABE->APPCAST_REQ:localhost:9481, APPCAST_REQ_ALL->APPCAST_REQ:localhost:9481 "
      "& APPCAST_REQ:localhost:9482, X->Y:224.1.1.11:24468:multicast_8");
  BOOST_TEST(s.contains("APPCAST_REQ_ALL", "APPCAST_REQ", "localhost:9482"));
  BOOST_TEST(s.contains("APPCAST_REQ_ALL", "APPCAST_REQ", "localhost:9481&localhost:9482"));
  BOOST_TEST(s.contains("X", "Y", "multicast_8"));
  BOOST_TEST(!s.contains("APPCAST_REQ_ABE", "APPCAST_REQ", "localhost:9482"));
  BOOST_TEST(!s.contains("APPCAST_REQ_ABE", "OTHER", "localhost:9481"));
  s.parse("");
  BOOST_TEST(s.size() == 0u);
}
