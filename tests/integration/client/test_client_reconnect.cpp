#define BOOST_TEST_MODULE client_reconnect
#include <atomic>
#include <boost/test/unit_test.hpp>

#include "ClientFixture.h"
#include "MOOSDBProcess.h"

using moos::test::collectUntil;
using moos::test::countKey;
using moos::test::startClient;

BOOST_AUTO_TEST_CASE(subscriptions_survive_a_db_restart) {
  auto db = std::make_unique<moos::test::MOOSDBProcess>();
  int port = db->port();
  auto sub = std::make_unique<MOOSAsyncCommClient>();
  std::atomic<int> connects{0}, disconnects{0};
  sub->SetOnConnectCallBack([&] { ++connects; });
  sub->SetOnDisconnectCallBack([&] { ++disconnects; });
  MOOSClientOptions o;
  o.host = "127.0.0.1";
  o.port = port;
  o.name = "sub";
  o.quiet = true;
  BOOST_REQUIRE(sub->Run(o));
  BOOST_REQUIRE(sub->WaitUntilConnected(5));
  sub->Register("R", 0);
  sub->Register("WILD_*", "*", 0);

  {
    auto pub = startClient("pub", port);
    BOOST_REQUIRE(pub->WaitUntilConnected(5));
    MOOSMSG_LIST mail;
    BOOST_REQUIRE(collectUntil(*sub, mail, [&](const MOOSMSG_LIST& m) {
      pub->Notify("R", 1.0);
      return countKey(m, "R") > 0;
    }));
  }

  db.reset();  // the DB dies
  BOOST_REQUIRE(moos::test::waitFor([&] { return disconnects == 1; }));
  BOOST_CHECK(!sub->IsConnected());
  sub->Notify("DURING", 5.0);  // posted while there is no DB

  db = std::make_unique<moos::test::MOOSDBProcess>(
      std::vector<std::string>{"--moos_port=" + std::to_string(port)});
  BOOST_REQUIRE(sub->WaitUntilConnected(10));
  BOOST_CHECK_EQUAL(connects.load(), 2);

  auto pub = startClient("pub2", port);
  BOOST_REQUIRE(pub->WaitUntilConnected(5));
  pub->Register("DURING", 0);
  MOOSMSG_LIST mail;
  // Nobody re-registered by hand: the client restored both subscriptions.
  BOOST_REQUIRE(collectUntil(*sub, mail, [&](const MOOSMSG_LIST& m) {
    pub->Notify("R", 2.0);
    pub->Notify("WILD_1", 3.0);
    return countKey(m, "R") > 0 && countKey(m, "WILD_1") > 0;
  }));
  MOOSMSG_LIST pubmail;
  BOOST_CHECK(
      collectUntil(*pub, pubmail, [](const MOOSMSG_LIST& m) { return countKey(m, "DURING"); }));
  BOOST_CHECK_EQUAL(sub->GetDroppedOutboxCount(), 0u);
}
