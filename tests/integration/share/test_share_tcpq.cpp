// pShare between two MOOS communities on this host through LCM's tcpq provider and our
// pShareHub: works without multicast and without root.
#include <boost/test/unit_test.hpp>

#include "SharingChecks.h"

using namespace moos::test;

BOOST_AUTO_TEST_CASE(two_communities_through_a_hub) {
  ShareHubProcess hub;
  const int port = freeUdpPort();  // only a route number here: the hub carries everything
  const std::vector<std::string> args{"--transport=" + hub.transport()};
  ShareCommunity bravo("bravo", bravoBlock(port), nullptr, args);
  ShareCommunity alpha("alpha", alphaBlock(port), nullptr, args);
  checkSharing(alpha, bravo, port);
}

BOOST_AUTO_TEST_CASE(transport_from_the_environment_and_no_hub_is_reported) {
  // PSHARE_TRANSPORT chooses the transport when neither block nor command line does; with
  // no hub there pShare keeps running and says why nothing goes out.
  const int dead_port = freeUdpPort();  // as a TCP port: nobody listens there, most likely
  const std::string hub = "tcpq://127.0.0.1:" + std::to_string(dead_port);
  MOOSDBProcess db;
  const std::string mission = writeTempFile(
      "ServerHost = 127.0.0.1\nServerPort = " + std::to_string(db.port()) +
          "\nCommunity = alpha\nProcessConfig = pShare\n{\n  Output = X->localhost:9300\n}\n",
      ".moos");
  TestProcess pshare("pShare", {mission}, {"PSHARE_TRANSPORT=" + hub});
  BOOST_TEST(pshare.waitForOutput("ROUTING INFORMATION (" + hub + ")", 10));
  const std::string error = "pShare: LCM publish on pshare/127.0.0.1:9300 via " + hub + " failed";
  bool reported = false;
  for (int i = 0; i < 50 && !reported; ++i) {  // until pShare has X to send
    WireTestClient c(db.port());
    c.handshake("uTester");
    c.notify("X", double(i));
    reported = pshare.waitForOutput(error, 0.2, true);
  }
  BOOST_TEST(reported, pshare.errorOutput());
  BOOST_TEST(pshare.running());
  std::remove(mission.c_str());
}
