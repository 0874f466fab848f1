// A vehicle and a shoreside on "different hosts": two network namespaces joined by a veth
// pair (10.213.0.1 and 10.213.0.2, addresses that exist only inside them), each with its
// MOOSDB and pShare, sharing over LCM udpm with ttl 1 as a fleet does: the vehicle's node
// report to the shore's route, the shore's DEPLOY_ALL (static) and RETURN_ALL (added with
// PSHARE_CMD, as uFldShoreBroker does) to the vehicle's. Needs root, else skipped.
#include <boost/test/unit_test.hpp>

#include "SharingChecks.h"

using namespace moos::test;

namespace {

CMOOSMsg waitFor(WireTestClient& c, const std::string& key, double timeout_s) {
  auto mail = c.collect([&](const CMOOSMsg& m) { return m.GetKey() == key; }, timeout_s);
  return !mail.empty() && mail.back().GetKey() == key ? mail.back() : CMOOSMsg();
}

// Posts `src` in `from` until `dest` arrives at `to` (the path may take a moment to open).
CMOOSMsg shareUntilArrived(ShareCommunity& from, const std::string& src, const std::string& value,
                           WireTestClient& to, const std::string& dest) {
  to.registerVar(dest);
  for (int i = 0; i < 50; ++i) {
    from.client().notify(src, value);
    CMOOSMsg m = waitFor(to, dest, 0.2);
    if (m.GetKey() == dest) return m;
  }
  return {};
}

}  // namespace

BOOST_AUTO_TEST_CASE(vehicle_and_shoreside_in_two_namespaces) {
  if (!NetNamespace::unavailable().empty()) skipExecutable(NetNamespace::unavailable());
  NetNamespace vehicle_ns("vehicle", false), shore_ns("shore", false);
  NetNamespace::link(vehicle_ns, "10.213.0.1", shore_ns, "10.213.0.2");

  ShareCommunity shore("shoreside",
                       "  Input = route = localhost:9200\n"
                       "  Output = src_name=DEPLOY_ALL, dest_name=DEPLOY, route=10.213.0.1:9201\n",
                       &shore_ns);
  ShareCommunity vehicle("henry",
                         "  Input = route = localhost:9201, white_list = DEPLOY & RETURN\n"
                         "  Output = src_name=NODE_REPORT_LOCAL, dest_name=NODE_REPORT, "
                         "route=10.213.0.2:9200\n",
                         &vehicle_ns);
  BOOST_REQUIRE(shore.waitReady("DEPLOY_ALL->", "localhost:9200", 10));
  BOOST_REQUIRE(vehicle.waitReady("NODE_REPORT_LOCAL->", "localhost:9201", 10));

  auto shore_rx = shore.newClient("uWatch");
  CMOOSMsg report = shareUntilArrived(vehicle, "NODE_REPORT_LOCAL", "NAME=henry,X=10,Y=-5",
                                      *shore_rx, "NODE_REPORT");
  BOOST_REQUIRE_MESSAGE(report.GetKey() == "NODE_REPORT",
                        vehicle.pshare().errorOutput() + shore.pshare().errorOutput());
  BOOST_TEST(report.GetString() == "NAME=henry,X=10,Y=-5");
  BOOST_TEST(report.GetSource() == "uTester");
  BOOST_TEST(report.GetCommunity() == "henry");

  auto vehicle_rx = vehicle.newClient("uWatch");
  CMOOSMsg deploy = shareUntilArrived(shore, "DEPLOY_ALL", "true", *vehicle_rx, "DEPLOY");
  BOOST_REQUIRE(deploy.GetKey() == "DEPLOY");
  BOOST_TEST(deploy.GetString() == "true");
  BOOST_TEST(deploy.GetCommunity() == "shoreside");

  shore.client().notify("PSHARE_CMD",
                        "cmd=output,src_name=RETURN_ALL,dest_name=RETURN,route=10.213.0.1:9201");
  BOOST_REQUIRE(shore.waitReady("RETURN_ALL->RETURN:10.213.0.1:9201", "", 10));
  CMOOSMsg ret = shareUntilArrived(shore, "RETURN_ALL", "true", *vehicle_rx, "RETURN");
  BOOST_TEST(ret.GetKey() == "RETURN");
}
