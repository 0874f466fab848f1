// pHostInfo's address choice and posts (users guide ch. 55), with made-up interfaces.
#include <boost/test/unit_test.hpp>

#include "HostInfoPublisher.h"

namespace {
const std::vector<NetInterface> kLaptop = {
    {"wlan0", "169.224.126.40"}, {"docker0", "172.17.0.1"}, {"eth0", "118.10.24.23"}};

std::string valueOf(const Postings& posts, const std::string& var) {
  for (const Posting& p : posts)
    if (p.var == var) return p.sval;
  return "<none>";
}

HostInfoSettings settings() {
  HostInfoSettings s;
  s.community = "shoreside";
  s.port_db = "9470";
  s.timewarp = "10";
  return s;
}
}  // namespace

// 55.4.1: ethernet takes precedence over the wireless connection.
BOOST_AUTO_TEST_CASE(ethernet_is_preferred_and_all_addresses_listed) {
  const HostIPResult r = chooseHostIP(kLaptop, {});
  BOOST_TEST(r.ip == "118.10.24.23");
  BOOST_TEST(r.all == (std::vector<std::string>{"118.10.24.23", "169.224.126.40", "172.17.0.1"}));
  BOOST_TEST(r.verbose ==
             "LINUX_ETHERNET=118.10.24.23,LINUX_WIFI=169.224.126.40,LINUX_DOCKER0=172.17.0.1");
}

BOOST_AUTO_TEST_CASE(prefer_interface_picks_among_several) {
  HostIPOptions o;
  o.prefer_interface = "wifi";
  BOOST_TEST(chooseHostIP(kLaptop, o).ip == "169.224.126.40");
  o.prefer_interface = "docker0";
  BOOST_TEST(chooseHostIP(kLaptop, o).ip == "172.17.0.1");
}

BOOST_AUTO_TEST_CASE(a_forced_address_wins_and_a_default_fills_in) {
  HostIPOptions o;
  o.force_hostip = "localhost";
  const HostIPResult forced = chooseHostIP(kLaptop, o);
  BOOST_TEST(forced.ip == "localhost");
  BOOST_TEST(forced.verbose == "USER_HARD_CONFIGURED=localhost");  // as the original posts
  BOOST_TEST(forced.forced);
  HostIPOptions d;
  d.default_hostip = "192.168.0.55";
  const HostIPResult none = chooseHostIP({{"lo", "127.0.0.1"}}, d);
  BOOST_TEST(none.ip == "192.168.0.55");
  BOOST_TEST(none.defaulted);
}

BOOST_AUTO_TEST_CASE(the_machines_own_interfaces_are_ipv4_and_not_loopback) {
  for (const NetInterface& i : systemInterfaces()) {
    BOOST_TEST(i.ipv4.find('.') != std::string::npos);
    BOOST_TEST(i.ipv4.rfind("127.", 0) != 0u);
  }
}

// The m2_berta shoreside: default_hostip_force = localhost, pShare on localhost:9480.
BOOST_AUTO_TEST_CASE(posts_match_the_m2_berta_shoreside) {
  HostInfoSettings s = settings();
  s.ip.force_hostip = "localhost";
  HostInfoPublisher p(s);
  p.onInputSummary("localhost:9480");
  const Postings posts = p.iterate(100, kLaptop);
  BOOST_TEST(valueOf(posts, "PHI_HOST_IP") == "localhost");
  BOOST_TEST(valueOf(posts, "PHI_HOST_IP_ALL") == "localhost");
  BOOST_TEST(valueOf(posts, "PHI_HOST_IP_VERBOSE") == "USER_HARD_CONFIGURED=localhost");
  BOOST_TEST(valueOf(posts, "PHI_HOST_PORT_DB") == "9470");
  BOOST_TEST(valueOf(posts, "PHI_HOST_INFO") ==
             "community=shoreside,hostip=localhost,port_db=9470,port_udp=9480,"
             "pshare_iroutes=localhost:9480,hostip_alts=,timewarp=10");
}

BOOST_AUTO_TEST_CASE(host_info_waits_briefly_for_pshare_then_reposts_every_ten_seconds) {
  HostInfoPublisher p(settings());
  Postings first = p.iterate(0, kLaptop);
  BOOST_TEST(valueOf(first, "PHI_HOST_IP") == "118.10.24.23");
  BOOST_TEST(valueOf(first, "PHI_HOST_INFO") == "<none>");  // no pShare routes yet
  BOOST_TEST(p.iterate(1, kLaptop).empty());
  p.onInputSummary("localhost:9200");
  Postings with_routes = p.iterate(2, kLaptop);
  BOOST_TEST(valueOf(with_routes, "PHI_HOST_INFO") ==
             "community=shoreside,hostip=118.10.24.23,port_db=9470,port_udp=9200,"
             "pshare_iroutes=localhost:9200,hostip_alts=169.224.126.40:172.17.0.1,timewarp=10");
  BOOST_TEST(p.iterate(11, kLaptop).empty());
  BOOST_TEST(valueOf(p.iterate(12, kLaptop), "PHI_HOST_INFO") != "<none>");
  p.requestRepost();  // HOST_INFO_REQUEST
  BOOST_TEST(valueOf(p.iterate(13, kLaptop), "PHI_HOST_IP") == "118.10.24.23");
  p.onInputSummary("localhost:9200");  // unchanged: no extra post
  BOOST_TEST(p.iterate(14, kLaptop).empty());
}

BOOST_AUTO_TEST_CASE(without_pshare_host_info_goes_out_after_five_seconds) {
  HostInfoPublisher p(settings());
  p.iterate(0, kLaptop);
  BOOST_TEST(p.iterate(4, kLaptop).empty());
  BOOST_TEST(valueOf(p.iterate(5, kLaptop), "PHI_HOST_INFO").find("pshare_iroutes=,") !=
             std::string::npos);
}
