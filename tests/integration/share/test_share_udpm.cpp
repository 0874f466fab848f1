// pShare between two MOOS communities on one host over LCM udpm. Loopback multicast needs a
// route: as root the test makes its own network namespace with 224.0.0.0/4 on lo (which
// also keeps its fixed udpm ports away from other tests); otherwise it uses this host's
// multicast route with ttl 0 (nothing leaves the host), and skips when there is none.
#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <memory>

#include "SharingChecks.h"

using namespace moos::test;

BOOST_AUTO_TEST_CASE(two_communities_over_udpm_on_one_host) {
  std::unique_ptr<NetNamespace> ns;
  if (NetNamespace::unavailable().empty()) {
    ns = std::make_unique<NetNamespace>("udpm");
  } else if (std::system("ip route get 239.255.76.67 > /dev/null 2>&1") != 0) {
    skipExecutable(NetNamespace::unavailable() + ", and this host has no multicast route");
  }
  int port = 0;
  {
    NetNamespace::Inside inside(ns.get());
    port = freeUdpPort();
  }
  ShareCommunity bravo("bravo", bravoBlock(port), ns.get());
  ShareCommunity alpha("alpha", alphaBlock(port), ns.get());
  checkSharing(alpha, bravo, port);
}
