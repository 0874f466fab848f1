// HostRecord: the PHI_HOST_INFO, NODE_BROKER_PING and NODE_BROKER_ACK strings, as the
// original posts them in the m2_berta logs (../shared/fixtures/logs/m2_berta_nowhitelist).
#include <boost/test/unit_test.hpp>

#include "HostRecord.h"

BOOST_AUTO_TEST_CASE(phi_host_info_of_the_m2_berta_shoreside_round_trips) {
  const std::string logged =
      "community=shoreside,hostip=localhost,port_db=9470,port_udp=9480,"
      "pshare_iroutes=localhost:9480,hostip_alts=,timewarp=10";
  const HostRecord r = HostRecord::parse(logged);
  BOOST_TEST(r.community == "shoreside");
  BOOST_TEST(r.pshare_iroutes == "localhost:9480");
  BOOST_TEST(r.complete());
  BOOST_TEST(r.warp() == 10.0);
  BOOST_TEST(r.hostInfoSpec() == logged);
}

BOOST_AUTO_TEST_CASE(ping_and_ack_keep_the_originals_field_order) {
  const std::string ping =
      "community=abe,hostip=localhost,port_db=9471,port_udp=9481,pshare_iroutes=localhost:9481,"
      "timewarp=10,time=17979067187.55,key=0";
  BOOST_TEST(HostRecord::parse(ping).pingSpec() == ping);
  const std::string ack =
      "community=shoreside,hostip=localhost,port_db=9470,port_udp=9480,"
      "pshare_iroutes=localhost:9480,timewarp=10,status=ok,key=0,id=38";
  const HostRecord a = HostRecord::parse(ack);
  BOOST_TEST(a.status == "ok");
  BOOST_TEST(a.id == "38");
  BOOST_TEST(a.ackSpec() == ack);
}

// The guide's ping (94.2.2) uses older names: host, port, time_warp.
BOOST_AUTO_TEST_CASE(the_guides_older_ping_names_are_read) {
  const HostRecord r = HostRecord::parse(
      "community=henry,host=192.168.1.22,port=9000,time_warp=10,"
      "pshare_iroutes=192.168.1.22:9200,time=1325178800.81");
  BOOST_TEST(r.hostip == "192.168.1.22");
  BOOST_TEST(r.port_db == "9000");
  BOOST_TEST(r.timewarp == "10");
  BOOST_TEST(r.complete());
}

BOOST_AUTO_TEST_CASE(host_info_without_pshare_routes_is_incomplete) {
  BOOST_TEST(!HostRecord::parse("community=abe,hostip=10.0.0.5,timewarp=1").complete());
  BOOST_TEST(!HostRecord::parse("").complete());
}

BOOST_AUTO_TEST_CASE(time_warps_compare_as_numbers) {
  BOOST_TEST(sameTimeWarp("10", 10));
  BOOST_TEST(sameTimeWarp("10.0", 10));
  BOOST_TEST(!sameTimeWarp("4", 10));
  BOOST_TEST(!sameTimeWarp("", 1));
}

BOOST_AUTO_TEST_CASE(same_host_ignores_the_ping_time) {
  HostRecord a = HostRecord::parse("community=abe,hostip=h,pshare_iroutes=h:1,timewarp=1,time=5");
  HostRecord b = a;
  b.time = "6";
  BOOST_TEST(a.sameHost(b));
  b.hostip = "other";
  BOOST_TEST(!a.sameHost(b));
}

BOOST_AUTO_TEST_CASE(the_brokers_report_lines_align_their_labels) {
  const HostRecord r = HostRecord::parse(
      "community=abe,hostip=10.0.0.5,port_db=9471,port_udp=9481,pshare_iroutes=10.0.0.5:9481,"
      "timewarp=10");
  BOOST_TEST(r.reportLines() ==
             "     Community: abe\n        HostIP: 10.0.0.5\n   Port MOOSDB: 9471\n"
             "     Time Warp: 10\n       IRoutes: 10.0.0.5:9481\n");
}
