// The original's Alpha log (../shared/fixtures/logs/alpha_warp10) replayed at 10x into a
// MOOSDB: a scope sees every NAV_X of log seconds 100 to 130, in the log's order, spaced as
// the log spaced them divided by ten.
#include <boost/test/unit_test.hpp>
#include <chrono>
#include <cstdlib>

#include "AlogReader.h"
#include "MOOSDBProcess.h"
#include "TestProcess.h"
#include "WireTestClient.h"

using namespace moos::test;

BOOST_AUTO_TEST_CASE(alpha_at_ten_times) {
  const std::string alog =
      std::string(std::getenv("MOOSIVP_SHARED")) + "/fixtures/logs/alpha_warp10/alpha_warp10.alog";
  // What the log holds: NAV_X between 100 and 130, in time order (stable).
  std::vector<std::pair<double, double>> expected;
  AlogReader r;
  BOOST_REQUIRE(r.open(alog));
  AlogEntry e;
  while (r.nextEntry(e)) {
    double v = 0;
    if (e.var == "NAV_X" && e.timestamp >= 100 && e.timestamp <= 130 && numericValue(e, v))
      expected.emplace_back(e.timestamp, v);
  }
  std::stable_sort(expected.begin(), expected.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  BOOST_REQUIRE(expected.size() > 50u);  // every half second of the log

  MOOSDBProcess db;
  WireTestClient scope(db.port());
  scope.handshake("scope");
  scope.registerVar("NAV_X");
  TestProcess play("uPlayback", {alog, "--port=" + std::to_string(db.port()), "--speed=10",
                                 "--start=100", "--end=130", "--var=NAV_X"});
  std::vector<std::pair<double, double>> got;  // arrival (wall), value
  while (got.size() < expected.size()) {
    auto packet = scope.receivePacket(10);
    BOOST_REQUIRE_MESSAGE(packet, got.size() << " of " << expected.size() << " NAV_X came");
    for (const CMOOSMsg& m : *packet)
      if (m.GetKey() == "NAV_X")
        got.emplace_back(
            std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
                .count(),
            m.GetDouble());
  }
  BOOST_REQUIRE(play.waitExit(20).has_value());
  for (size_t i = 0; i < expected.size(); ++i)
    BOOST_TEST(got[i].second == expected[i].second, "value " << i);
  // The whole span at a tenth of the log's; most gaps within 30 ms of the log's / 10.
  const double span = (expected.back().first - expected.front().first) / 10;
  BOOST_TEST(got.back().first - got.front().first == span, boost::test_tools::tolerance(0.15));
  size_t near = 0;
  for (size_t i = 1; i < got.size(); ++i) {
    const double want = (expected[i].first - expected[i - 1].first) / 10;
    near += std::abs((got[i].first - got[i - 1].first) - want) < 0.03;
  }
  BOOST_TEST(near > got.size() * 8 / 10, near << " of " << got.size() << " gaps near the log's");
}
