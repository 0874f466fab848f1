#include <boost/test/unit_test.hpp>
#include <thread>

#include "ClientFixture.h"
#include "MOOSDBProcess.h"
#include "MOOSTime.h"

using moos::test::collectUntil;
using moos::test::countKey;
using moos::test::startClient;

BOOST_AUTO_TEST_CASE(doubles_strings_binary_through_the_db) {
  moos::test::MOOSDBProcess db({}, "Community = pubsub\n");
  auto sub = startClient("sub", db.port());
  auto pub = startClient("pub", db.port());
  BOOST_REQUIRE(sub->WaitUntilConnected(5));
  BOOST_REQUIRE(pub->WaitUntilConnected(5));
  BOOST_CHECK_EQUAL(sub->GetCommunityName(), "pubsub");
  BOOST_CHECK(sub->Register("D", 0));
  BOOST_CHECK(sub->Register("S", 0));
  BOOST_CHECK(sub->Register("B", 0));
  BOOST_REQUIRE(moos::test::waitFor([&] {
    MOOSMSG_LIST answers;
    // The DB knows the variables once the registrations are processed.
    return pub->ServerRequest("VAR_SUMMARY", answers, 1) &&
           answers.front().GetString().find("S") != std::string::npos;
  }));

  std::string big(1 << 20, '\0');
  for (size_t i = 0; i < big.size(); ++i) big[i] = static_cast<char>(i * 31 + 7);
  BOOST_CHECK(pub->Notify("D", 3.5, "aux-d"));
  BOOST_CHECK(pub->Notify("S", "hello, moos", "aux-s"));
  BOOST_CHECK(pub->Notify("B", static_cast<const void*>(big.data()), big.size()));
  BOOST_CHECK(!pub->Notify("B", static_cast<const void*>(big.data()), 0));  // empty binary refused

  MOOSMSG_LIST mail;
  BOOST_REQUIRE(collectUntil(*sub, mail, [](const MOOSMSG_LIST& m) { return m.size() >= 3; }));
  auto it = mail.begin();
  BOOST_CHECK(it->IsDouble());
  BOOST_CHECK_EQUAL(it->GetKey(), "D");
  BOOST_CHECK_EQUAL(it->GetDouble(), 3.5);
  BOOST_CHECK_EQUAL(it->GetSource(), "pub");
  BOOST_CHECK_EQUAL(it->GetSourceAux(), "aux-d");
  BOOST_CHECK_EQUAL(it->GetCommunity(), "pubsub");
  ++it;
  BOOST_CHECK(it->IsString());
  BOOST_CHECK_EQUAL(it->GetString(), "hello, moos");
  BOOST_CHECK_EQUAL(it->GetSourceAux(), "aux-s");
  ++it;
  BOOST_CHECK(it->IsBinary());
  BOOST_CHECK(it->GetString() == big);
}

BOOST_AUTO_TEST_CASE(many_messages_arrive_complete_and_in_order) {
  moos::test::MOOSDBProcess db;
  auto sub = startClient("sub", db.port());
  auto pub = startClient("pub", db.port());
  BOOST_REQUIRE(sub->WaitUntilConnected(5) && pub->WaitUntilConnected(5));
  sub->Register("N", 0);
  MOOSMSG_LIST probe;
  BOOST_REQUIRE(collectUntil(*sub, probe, [&](const MOOSMSG_LIST& m) {
    pub->Notify("N", -1.0);
    return !m.empty();
  }));
  // Drain the probes, then send a numbered run.
  pub->Flush(5);
  collectUntil(
      *sub, probe, [](const MOOSMSG_LIST&) { return false; }, 0.3);
  const int n = 20000;
  for (int i = 0; i < n; ++i) pub->Notify("N", double(i));
  MOOSMSG_LIST mail;
  BOOST_REQUIRE(collectUntil(
      *sub, mail, [&](const MOOSMSG_LIST& m) { return m.size() >= size_t(n); }, 20));
  int expect = 0;
  bool ordered = true;
  for (const CMOOSMsg& m : mail) ordered = ordered && m.GetDouble() == expect++;
  BOOST_CHECK(ordered);
  BOOST_CHECK_EQUAL(mail.size(), size_t(n));
}

BOOST_AUTO_TEST_CASE(wildcards_unregister_and_own_echo) {
  moos::test::MOOSDBProcess db;
  auto sub = startClient("sub", db.port());
  auto pubw = startClient("pubw", db.port());
  auto other = startClient("other", db.port());
  BOOST_REQUIRE(sub->WaitUntilConnected(5) && pubw->WaitUntilConnected(5) &&
                other->WaitUntilConnected(5));
  BOOST_CHECK(sub->Register("W_*", "pub*", 0));
  BOOST_CHECK(sub->Register("OWN", 0));
  MOOSMSG_LIST mail;
  BOOST_REQUIRE(collectUntil(*sub, mail, [&](const MOOSMSG_LIST& m) {
    sub->Notify("OWN", 1.0);  // own posts come back to a subscribed publisher
    return countKey(m, "OWN") > 0;
  }));
  pubw->Notify("W_A", 1.0);
  other->Notify("W_B", 2.0);  // first written by a source the pattern does not match
  pubw->Notify("X_A", 3.0);
  pubw->Notify("W_C", 4.0);
  mail.clear();
  BOOST_REQUIRE(collectUntil(*sub, mail, [](const MOOSMSG_LIST& m) { return countKey(m, "W_C"); }));
  collectUntil(
      *sub, mail, [](const MOOSMSG_LIST&) { return false; }, 0.3);
  BOOST_CHECK_EQUAL(countKey(mail, "W_A"), 1u);
  BOOST_CHECK_EQUAL(countKey(mail, "W_B"), 0u);
  BOOST_CHECK_EQUAL(countKey(mail, "X_A"), 0u);

  BOOST_CHECK(sub->UnRegister("OWN"));
  BOOST_CHECK(!sub->UnRegister("OWN"));
  BOOST_CHECK(sub->UnRegister("W_*", "pub*"));
  sub->Flush(5);
  MOOSMSG_LIST answers;
  sub->ServerRequest("VAR_SUMMARY", answers, 2);  // a round trip: the unregisters are in
  mail.clear();
  sub->Notify("OWN", 2.0);
  pubw->Notify("W_A", 5.0);
  pubw->Flush(5);
  collectUntil(
      *sub, mail, [](const MOOSMSG_LIST&) { return false; }, 0.5);
  BOOST_CHECK_EQUAL(countKey(mail, "OWN"), 0u);
  BOOST_CHECK_EQUAL(countKey(mail, "W_A"), 0u);
}

BOOST_AUTO_TEST_CASE(server_request_keeps_other_mail) {
  moos::test::MOOSDBProcess db;
  auto c = startClient("asker", db.port());
  BOOST_REQUIRE(c->WaitUntilConnected(5));
  c->Register("MINE", 0);
  c->Notify("MINE", 1.0);
  MOOSMSG_LIST answers;
  BOOST_REQUIRE(c->ServerRequest("VAR_SUMMARY", answers, 3));
  BOOST_CHECK_EQUAL(answers.front().GetKey(), "VAR_SUMMARY");
  BOOST_CHECK(answers.front().GetString().find("MINE") != std::string::npos);
  MOOSMSG_LIST mail;
  BOOST_CHECK(collectUntil(*c, mail, [](const MOOSMSG_LIST& m) { return countKey(m, "MINE"); }));
}

BOOST_AUTO_TEST_CASE(duplicate_name_is_poisoned) {
  moos::test::MOOSDBProcess db;
  auto first = startClient("same", db.port());
  BOOST_REQUIRE(first->WaitUntilConnected(5));
  auto second = startClient("same", db.port());
  BOOST_CHECK(!second->WaitUntilConnected(3));
  BOOST_CHECK(second->IsPoisoned());
  BOOST_CHECK(second->GetPoisonReason().find("same") != std::string::npos);
  BOOST_CHECK(first->IsConnected());
}

BOOST_AUTO_TEST_CASE(time_warp_stamps) {
  moos::test::MOOSDBProcess db({"--moos_time_warp=10"});
  SetMOOSTimeWarp(10);
  auto sub = startClient("sub", db.port());
  auto pub = startClient("pub", db.port());
  BOOST_REQUIRE(sub->WaitUntilConnected(5) && pub->WaitUntilConnected(5));
  sub->Register("T", 0);
  MOOSMSG_LIST mail;
  BOOST_REQUIRE(collectUntil(*sub, mail, [&](const MOOSMSG_LIST& m) {
    pub->Notify("T", 1.0);
    return !m.empty();
  }));
  double ratio = mail.front().GetTime() / MOOSRealTime();
  BOOST_CHECK_CLOSE(ratio, 10.0, 0.01);
  SetMOOSTimeWarp(1);
}

BOOST_AUTO_TEST_CASE(posts_before_the_db_exists_are_delivered) {
  // A client started before its DB keeps trying and sends what waited.
  int port = 0;
  {
    moos::test::MOOSDBProcess probe;
    port = probe.port();
  }
  auto early = startClient("early", port);
  early->Notify("EARLY", 7.0);
  moos::test::MOOSDBProcess db({"--moos_port=" + std::to_string(port)});
  BOOST_REQUIRE(early->WaitUntilConnected(5));
  auto sub = startClient("sub", db.port());
  BOOST_REQUIRE(sub->WaitUntilConnected(5));
  sub->Register("EARLY", 0);
  MOOSMSG_LIST mail;
  BOOST_REQUIRE(collectUntil(*sub, mail, [](const MOOSMSG_LIST& m) { return !m.empty(); }));
  BOOST_CHECK_EQUAL(mail.front().GetDouble(), 7.0);
}

BOOST_AUTO_TEST_CASE(tiny_bounds_slow_down_but_never_drop) {
  moos::test::MOOSDBProcess db;
  auto make = [&](const std::string& name) {
    auto c = std::make_unique<MOOSAsyncCommClient>();
    MOOSClientOptions o;
    o.host = "127.0.0.1";
    o.port = db.port();
    o.name = name;
    o.quiet = true;
    o.max_inbox_bytes = 2000;  // a few dozen messages
    o.max_outbox_bytes = 2000;
    c->Run(o);
    return c;
  };
  auto sub = make("sub");
  auto pub = make("pub");
  BOOST_REQUIRE(sub->WaitUntilConnected(5) && pub->WaitUntilConnected(5));
  sub->Register("Q", 0);
  MOOSMSG_LIST mail;
  BOOST_REQUIRE(collectUntil(*sub, mail, [&](const MOOSMSG_LIST& m) {
    pub->Notify("Q", -1.0);
    return !m.empty();
  }));
  pub->Flush(5);
  collectUntil(
      *sub, mail, [](const MOOSMSG_LIST&) { return false; }, 0.3);
  mail.clear();
  const int n = 5000;
  std::thread poster([&] {
    for (int i = 0; i < n; ++i) pub->Notify("Q", double(i));  // blocks while the outbox is full
  });
  // Fetch slowly, so the subscriber's inbox fills and its reading pauses.
  BOOST_CHECK(collectUntil(
      *sub, mail,
      [&](const MOOSMSG_LIST& m) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        return m.size() >= size_t(n);
      },
      60));
  poster.join();
  BOOST_CHECK_EQUAL(mail.size(), size_t(n));
  int expect = 0;
  bool ordered = true;
  for (const CMOOSMsg& m : mail) ordered = ordered && m.GetDouble() == expect++;
  BOOST_CHECK(ordered);
}

BOOST_AUTO_TEST_CASE(a_closed_client_can_run_again) {
  moos::test::MOOSDBProcess db;
  MOOSAsyncCommClient c;
  BOOST_REQUIRE(c.Run("127.0.0.1", db.port(), "again"));
  BOOST_REQUIRE(c.WaitUntilConnected(5));
  c.Close();
  BOOST_CHECK(!c.IsConnected());
  BOOST_CHECK(!c.Notify("X", 1.0));  // closed: refused
  // Another name: the DB may not have seen the first connection close yet.
  BOOST_REQUIRE(c.Run("127.0.0.1", db.port(), "again2"));
  BOOST_CHECK(c.WaitUntilConnected(10));
}

BOOST_AUTO_TEST_CASE(sixteen_mib_binary_round_trip) {
  moos::test::MOOSDBProcess db;
  auto sub = startClient("sub", db.port());
  auto pub = startClient("pub", db.port());
  BOOST_REQUIRE(sub->WaitUntilConnected(5) && pub->WaitUntilConnected(5));
  sub->Register("HUGE", 0);
  MOOSMSG_LIST answers;
  BOOST_REQUIRE(sub->ServerRequest("VAR_SUMMARY", answers, 3));  // the registration is in
  std::vector<unsigned char> data(16u << 20);
  for (size_t i = 0; i < data.size(); ++i) data[i] = static_cast<unsigned char>(i ^ (i >> 9));
  BOOST_REQUIRE(pub->Notify("HUGE", data));
  MOOSMSG_LIST mail;
  BOOST_REQUIRE(collectUntil(*sub, mail, [](const MOOSMSG_LIST& m) { return !m.empty(); }, 20));
  BOOST_CHECK(mail.front().IsBinary());
  BOOST_CHECK(mail.front().GetBinaryDataAsVector() == data);
}
