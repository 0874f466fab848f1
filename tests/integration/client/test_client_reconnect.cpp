#include <atomic>
#include <chrono>
#include <thread>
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

// An app started just before its MOOSDB listens (pAntler launches them MSBetweenLaunches
// apart) must not lose a whole reconnect interval: the first retries come after 50, 100,
// 200 ms..., growing to reconnect_interval_s (1 s), so the client connects well within the
// second that a fixed 1 s retry would cost.
BOOST_AUTO_TEST_CASE(a_client_started_before_the_db_connects_soon_after_it_listens) {
  int port = 0;
  {
    moos::test::MOOSDBProcess probe;  // a port that was free a moment ago
    port = probe.port();
  }
  auto client = std::make_unique<MOOSAsyncCommClient>();
  MOOSClientOptions o;
  o.host = "127.0.0.1";
  o.port = port;
  o.name = "early";
  o.quiet = true;
  BOOST_CHECK_EQUAL(o.reconnect_interval_s, 1.0);
  BOOST_CHECK_EQUAL(o.reconnect_initial_s, 0.05);
  o.reconnect_interval_s = 2.0;  // the cap: a fixed-interval retry would wait ~1.9 s here
  BOOST_REQUIRE(client->Run(o));
  std::this_thread::sleep_for(std::chrono::milliseconds(120));  // first attempts fail
  BOOST_CHECK(!client->IsConnected());
  moos::test::MOOSDBProcess db({"--moos_port=" + std::to_string(port)});
  const auto listening = std::chrono::steady_clock::now();
  BOOST_REQUIRE(client->WaitUntilConnected(5));
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - listening).count();
  BOOST_TEST_MESSAGE("connected " << waited << " s after the DB listened");
  // Attempts at about 0.05, 0.15, 0.35, 0.75, 1.55 s after Run(): with the DB up at ~0.15 s
  // the connection follows at 0.35 (0.75 if the DB was slow to start); a fixed-interval
  // retry would wait until 2 s.
  BOOST_CHECK_LT(waited, 1.0);
}
