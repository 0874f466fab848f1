#include "SharingChecks.h"

#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <iostream>
#include <map>

namespace moos::test {

std::string alphaBlock(int port) {
  const std::string r = "localhost:" + std::to_string(port);
  return "  Output = src_name=D_VAL, route=" + r + "\n" +
         "  Output = src_name=S_VAL, dest_name=S_RENAMED, route=" + r + "\n" +
         "  Output = B_VAL->" + r + "\n" + "  Output = src_name=NAV_*, dest_name=V1_, route=" + r +
         "\n" + "  Output = *_OUT->^:" + r + "\n" + "  Output = SECRET->" + r + "\n" +
         "  Output = PROBE->" + r + "\n";
}

std::string bravoBlock(int port) {
  return "  Input = route=localhost:" + std::to_string(port) +
         ", white_list = D_VAL & S_RENAMED & B_VAL & V1_* & SPEED & PROBE & LATE\n";
}

bool waitForPath(ShareCommunity& alpha, WireTestClient& bravo_client, double timeout_s) {
  bravo_client.registerVar("PROBE");
  const int tries = static_cast<int>(timeout_s / 0.2);
  for (int i = 0; i < tries; ++i) {
    alpha.client().notify("PROBE", static_cast<double>(i));
    auto got = bravo_client.collect([](const CMOOSMsg& m) { return m.GetKey() == "PROBE"; }, 0.2);
    if (!got.empty() && got.back().GetKey() == "PROBE") return true;
  }
  return false;
}

void checkSharing(ShareCommunity& alpha, ShareCommunity& bravo, int port) {
  BOOST_REQUIRE_MESSAGE(alpha.waitReady("PROBE->PROBE:localhost:", "", 10),
                        alpha.pshare().output() + alpha.pshare().errorOutput());
  BOOST_REQUIRE_MESSAGE(bravo.waitReady("", "localhost:" + std::to_string(port), 10),
                        bravo.pshare().output() + bravo.pshare().errorOutput());
  auto rx = bravo.newClient("uWatch");
  for (const char* v : {"D_VAL", "S_RENAMED", "B_VAL", "V1_NAV_X", "SPEED", "SECRET", "LATE"})
    rx->registerVar(v);
  BOOST_REQUIRE_MESSAGE(waitForPath(alpha, *rx, 10),
                        "no path: " + alpha.pshare().errorOutput() + bravo.pshare().errorOutput());

  WireTestClient& tx = alpha.client();
  std::vector<CMOOSMsg> sent{tx.makeNotify("D_VAL", 3.25),
                             tx.makeNotify("S_VAL", "hello, world"),
                             tx.makeNotify("B_VAL", std::string("\0\1bin\xff", 6), 'B'),
                             tx.makeNotify("NAV_X", 7.0),
                             tx.makeNotify("SPEED_OUT", 2.5),
                             tx.makeNotify("SECRET", "not for bravo")};
  for (const CMOOSMsg& m : sent) tx.send({m});
  tx.notify("D_VAL", 4.5);  // the last one: everything before it has been through
  auto mail = rx->collect(
      [](const CMOOSMsg& m) { return m.GetKey() == "D_VAL" && m.GetDouble() == 4.5; }, 10);
  std::map<std::string, CMOOSMsg> got;
  for (const CMOOSMsg& m : mail)
    if (!got.count(m.GetKey())) got[m.GetKey()] = m;

  const std::map<std::string, std::string> arrives_as{{"D_VAL", "D_VAL"},
                                                      {"S_VAL", "S_RENAMED"},
                                                      {"B_VAL", "B_VAL"},
                                                      {"NAV_X", "V1_NAV_X"},
                                                      {"SPEED_OUT", "SPEED"}};
  for (const CMOOSMsg& m : sent) {
    if (m.GetKey() == "SECRET") continue;
    const std::string name = arrives_as.at(m.GetKey());
    BOOST_TEST_CONTEXT(m.GetKey() << " as " << name) {
      BOOST_REQUIRE(got.count(name));
      const CMOOSMsg& a = got[name];
      BOOST_TEST(a.GetType() == m.GetType());
      BOOST_TEST(a.GetDouble() == m.GetDouble());
      BOOST_TEST(a.GetString() == m.GetString());
      BOOST_TEST(a.GetSource() == "uTester");  // the app that wrote it in alpha
      BOOST_TEST(a.GetCommunity() == "alpha");
      BOOST_TEST(a.GetTime() == m.GetTime());
    }
  }
  BOOST_TEST(!got.count("SECRET"));  // not on bravo's white list

  // A route added at run time, as the brokers do.
  tx.notify("PSHARE_CMD", "cmd=output, src_name=LATE_SRC, dest_name=LATE, route=localhost:" +
                              std::to_string(port));
  BOOST_REQUIRE(alpha.waitReady("LATE_SRC->LATE:localhost:", "", 10));
  tx.notify("LATE_SRC", "late");
  mail = rx->collect([](const CMOOSMsg& m) { return m.GetKey() == "LATE"; }, 10);
  BOOST_REQUIRE(!mail.empty());
  BOOST_TEST(mail.back().GetKey() == "LATE");
  BOOST_TEST(mail.back().GetString() == "late");
}

void skipExecutable(const std::string& why) {
  std::cout << "SKIPPED: " << why << std::endl;
  std::_Exit(77);
}

}  // namespace moos::test
