// The client against a scripted server speaking the wire protocol, to check what the
// client sends and how it treats what it receives (spec §4.1, §6.1, §6.3, §9.1-9.2).
#include <sys/socket.h>
#include <sys/time.h>

#include <atomic>
#include <boost/asio.hpp>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <thread>

#include "ClientFixture.h"
#include "MOOSTime.h"
#include "WireCodec.h"

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using moos::test::collectUntil;
using moos::test::countKey;

namespace {

// One end of a scripted server: blocking reads with a time-out so a broken client fails the
// test instead of hanging it.
class ServerSide {
 public:
  explicit ServerSide(tcp::socket s) : sock_(std::move(s)) {
    timeval tv{5, 0};
    setsockopt(sock_.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
  }
  std::string readBytes(size_t n) {
    std::string out(n, '\0');
    asio::read(sock_, asio::buffer(out));
    return out;
  }
  std::vector<CMOOSMsg> readPacket() {
    std::string head = readBytes(4);
    uint32_t len = 0;
    for (int i = 3; i >= 0; --i) len = (len << 8) | static_cast<unsigned char>(head[i]);
    BOOST_REQUIRE(len >= 9 && len < (64u << 20));
    std::string packet = head + readBytes(len - 4);
    std::vector<CMOOSMsg> msgs;
    std::string why;
    BOOST_REQUIRE_MESSAGE(moos::wire::decodePacket(packet, msgs, why), why);
    return msgs;
  }
  void send(const std::vector<CMOOSMsg>& msgs) {
    asio::write(sock_, asio::buffer(moos::wire::encodePacket(msgs)));
  }
  // Banner and handshake; returns the handshake message.
  CMOOSMsg expectHandshake() {
    BOOST_CHECK(readBytes(32) == moos::wire::banner());
    auto msgs = readPacket();
    BOOST_REQUIRE_EQUAL(msgs.size(), 1u);
    return msgs[0];
  }
  void welcome(double skew, const std::string& host, const std::string& community) {
    CMOOSMsg w(MOOS_WELCOME, "", skew);
    w.m_sVal = "asynchronous";
    w.m_sSrcAux = "hostname=" + host;
    w.m_sOriginatingCommunity = community;
    send({w});
  }
  // Reads packets until `done(all messages so far)`; gives up after 50 packets.
  std::vector<CMOOSMsg> readUntil(const std::function<bool(const std::vector<CMOOSMsg>&)>& done) {
    std::vector<CMOOSMsg> all;
    for (int i = 0; i < 50 && !done(all); ++i) {
      auto msgs = readPacket();
      all.insert(all.end(), msgs.begin(), msgs.end());
    }
    BOOST_REQUIRE(done(all));
    return all;
  }
  void sendRaw(const std::string& bytes) { asio::write(sock_, asio::buffer(bytes)); }
  void close() { sock_.close(); }

 private:
  tcp::socket sock_;
};

struct Server {
  asio::io_context io;
  tcp::acceptor acceptor{io, tcp::endpoint(asio::ip::address_v4::loopback(), 0)};
  int port() const { return acceptor.local_endpoint().port(); }
  ServerSide accept() { return ServerSide(acceptor.accept()); }
};

}  // namespace

BOOST_AUTO_TEST_CASE(handshake_timing_posts_and_skew) {
  Server server;
  auto client = moos::test::startClient("probe", server.port());
  ServerSide s = server.accept();
  CMOOSMsg hello = s.expectHandshake();
  BOOST_CHECK_EQUAL(hello.GetMsgType(), MOOS_DATA);
  BOOST_CHECK_EQUAL(hello.GetType(), MOOS_STRING);
  BOOST_CHECK_EQUAL(hello.GetKey(), "asynchronous");
  BOOST_CHECK_EQUAL(hello.GetString(), "probe");
  BOOST_CHECK_LT(std::abs(hello.GetTime() - MOOSLocalTime()), 2.0);
  BOOST_CHECK(!client->IsConnected());

  s.welcome(100.0, "some-other-host", "fakecomm");  // another host: the skew applies
  BOOST_REQUIRE(client->WaitUntilConnected(5));
  BOOST_CHECK_EQUAL(client->GetCommunityName(), "fakecomm");
  BOOST_CHECK_EQUAL(client->GetDBHostName(), "some-other-host");
  BOOST_CHECK_CLOSE(GetMOOSSkew(), 100.0, 1e-6);

  // The first packet leads with TIMING, stamped with the local clock.
  auto first = s.readPacket();
  BOOST_REQUIRE(!first.empty());
  BOOST_CHECK_EQUAL(first[0].GetMsgType(), MOOS_TIMING);
  BOOST_CHECK_EQUAL(first[0].GetKey(), "_async_timing");
  BOOST_CHECK_EQUAL(first[0].GetDouble(), 0.0);
  BOOST_CHECK_LT(std::abs(first[0].GetTime() - MOOSLocalTime()), 2.0);

  client->Notify("A", 1.5, "aux");
  client->Notify("B", "text");
  client->Register("R", 0.5);
  client->Register("W*", "app?", 2);
  auto msgs = s.readUntil([](const std::vector<CMOOSMsg>& all) {
    for (const CMOOSMsg& m : all)
      if (m.GetMsgType() == MOOS_WILDCARD_REGISTER) return true;
    return false;
  });
  std::vector<CMOOSMsg> mine;
  for (const CMOOSMsg& m : msgs)
    if (m.GetMsgType() != MOOS_TIMING) mine.push_back(m);
  BOOST_REQUIRE_EQUAL(mine.size(), 4u);
  BOOST_CHECK_EQUAL(mine[0].GetKey(), "A");
  BOOST_CHECK_EQUAL(mine[0].GetMsgType(), MOOS_NOTIFY);
  BOOST_CHECK_EQUAL(mine[0].GetSource(), "probe");
  BOOST_CHECK_EQUAL(mine[0].GetSourceAux(), "aux");
  BOOST_CHECK_EQUAL(mine[0].GetMsgID(), 0);
  BOOST_CHECK_CLOSE(mine[0].GetTime() - MOOSLocalTime(), 100.0, 2.0);  // MOOS time = local + skew
  BOOST_CHECK_EQUAL(mine[1].GetString(), "text");
  BOOST_CHECK_EQUAL(mine[1].GetMsgID(), 1);
  BOOST_CHECK_EQUAL(mine[2].GetMsgType(), MOOS_REGISTER);
  BOOST_CHECK_EQUAL(mine[2].GetDouble(), 0.5);
  BOOST_CHECK_EQUAL(mine[2].GetSource(), "probe");
  BOOST_CHECK_EQUAL(mine[3].GetKey(), "probe");
  BOOST_CHECK_EQUAL(mine[3].GetString(), "AppPattern=app?,VarPattern=W*,Interval=2");

  // A TIMING echo: the DB clock 50 s ahead of the local one (no more welcome skew).
  CMOOSMsg echo(MOOS_TIMING, "_async_timing", MOOSLocalTime() + 50.0, MOOSLocalTime());
  echo.SetDoubleAux(0);
  s.send({echo});
  BOOST_CHECK(moos::test::waitFor([] { return GetMOOSSkew() < 96.0; }));  // 0.9*100 + 0.1*50

  // Server requests carry id -2 and their answers are picked out of the mail.
  std::thread asker([&] {
    MOOSMSG_LIST answers;
    BOOST_CHECK(client->ServerRequest("VAR_SUMMARY", answers, 5));
    BOOST_CHECK_EQUAL(answers.size(), 1u);
  });
  auto req = s.readUntil([](const std::vector<CMOOSMsg>& all) {
    for (const CMOOSMsg& m : all)
      if (m.GetMsgType() == MOOS_SERVER_REQUEST) return true;
    return false;
  });
  BOOST_CHECK_EQUAL(req.back().GetMsgID(), MOOS_ID_SERVER_REQUEST);
  CMOOSMsg other(MOOS_NOTIFY, "OTHER", 3.0);
  CMOOSMsg answer(MOOS_NOTIFY, "VAR_SUMMARY", std::string("A,B,R"));
  answer.m_nID = MOOS_ID_SERVER_REQUEST;
  s.send({other, answer});
  asker.join();
  MOOSMSG_LIST mail;
  BOOST_CHECK(collectUntil(*client, mail, [](const MOOSMSG_LIST& m) { return !m.empty(); }));
  BOOST_CHECK_EQUAL(mail.size(), 1u);
  BOOST_CHECK_EQUAL(mail.front().GetKey(), "OTHER");  // not lost to the request
  SetMOOSSkew(0);
}

BOOST_AUTO_TEST_CASE(consolidation_period_from_the_timing_echo_paces_writes) {
  Server server;
  auto client = moos::test::startClient("paced", server.port());
  ServerSide s = server.accept();
  s.expectHandshake();
  s.welcome(0, "h", "c");
  BOOST_REQUIRE(client->WaitUntilConnected(5));
  s.readPacket();  // the first TIMING
  CMOOSMsg echo(MOOS_TIMING, "_async_timing", MOOSLocalTime(), MOOSLocalTime());
  echo.SetDoubleAux(0.4);  // --response=paced:400
  s.send({echo});
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the echo is read
  client->Notify("P1", 1.0);
  auto first = s.readUntil([](const std::vector<CMOOSMsg>& all) {
    for (const CMOOSMsg& m : all)
      if (m.GetKey() == "P1") return true;
    return false;
  });
  auto sent1 = std::chrono::steady_clock::now();
  client->Notify("P2", 2.0);
  client->Notify("P3", 3.0);
  auto second = s.readUntil([](const std::vector<CMOOSMsg>& all) {
    for (const CMOOSMsg& m : all)
      if (m.GetKey() == "P3") return true;
    return false;
  });
  double gap = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent1).count();
  BOOST_CHECK_GT(gap, 0.3);
  size_t data = 0;
  for (const CMOOSMsg& m : second) data += m.GetMsgType() == MOOS_NOTIFY;
  BOOST_CHECK_EQUAL(data, 2u);  // both, once, after the pause
}

BOOST_AUTO_TEST_CASE(oversized_posts_are_refused) {
  Server server;
  auto client = std::make_unique<MOOSAsyncCommClient>();
  MOOSClientOptions o = moos::test::testClientOptions("probe", server.port());
  o.max_packet_bytes = 1 << 20;
  client->Run(o);
  std::string big(2 << 20, 'x');
  BOOST_CHECK(!client->Notify("BIG", big));
  BOOST_CHECK(client->Notify("SMALL", std::string(1000, 'y')));
}

BOOST_AUTO_TEST_CASE(null_led_packets_drop_only_the_null) {
  Server server;
  auto client = moos::test::startClient("probe", server.port());
  ServerSide s = server.accept();
  s.expectHandshake();
  s.welcome(0, "h", "c");
  BOOST_REQUIRE(client->WaitUntilConnected(5));
  CMOOSMsg m1(MOOS_NOTIFY, "M1", 1.0), m2(MOOS_NOTIFY, "M2", 2.0);
  CMOOSMsg null_msg(MOOS_NULL_MSG, "", MOOSLocalTime());
  s.send({m1});
  s.send({null_msg, m2});
  MOOSMSG_LIST mail;
  BOOST_REQUIRE(collectUntil(*client, mail, [](const MOOSMSG_LIST& m) { return m.size() >= 2; }));
  BOOST_CHECK_EQUAL(mail.front().GetKey(), "M1");
  BOOST_CHECK_EQUAL(mail.back().GetKey(), "M2");
}

BOOST_AUTO_TEST_CASE(reconnect_restores_registrations_before_waiting_mail) {
  Server server;
  std::atomic<int> lost{0};
  auto client = std::make_unique<MOOSAsyncCommClient>();
  client->SetOnDisconnectCallBack([&] { ++lost; });
  MOOSClientOptions o = moos::test::testClientOptions("probe", server.port());
  o.reconnect_interval_s = 0.2;
  client->Run(o);
  {
    ServerSide s = server.accept();
    s.expectHandshake();
    s.welcome(0, "h", "c");
    BOOST_REQUIRE(client->WaitUntilConnected(5));
    client->Register("KEEP", 0);
    client->Register("GONE", 0);
    client->UnRegister("GONE");
    client->Register("PAT*", "*", 0);
    s.readUntil([](const std::vector<CMOOSMsg>& all) {
      for (const CMOOSMsg& m : all)
        if (m.GetMsgType() == MOOS_WILDCARD_REGISTER) return true;
      return false;
    });
    s.close();
  }
  BOOST_REQUIRE(moos::test::waitFor([&] { return lost == 1; }));
  client->Notify("WAITED", 1.0);
  ServerSide s2 = server.accept();
  s2.expectHandshake();
  s2.welcome(0, "h", "c");
  auto msgs = s2.readUntil([](const std::vector<CMOOSMsg>& all) {
    for (const CMOOSMsg& m : all)
      if (m.GetKey() == "WAITED") return true;
    return false;
  });
  std::vector<std::string> order;
  for (const CMOOSMsg& m : msgs)
    if (m.GetMsgType() != MOOS_TIMING) order.push_back(std::string(1, m.GetMsgType()) + m.GetKey());
  BOOST_CHECK((order == std::vector<std::string>{"RKEEP", "*probe", "NWAITED"}));
}

BOOST_AUTO_TEST_CASE(poison_stops_the_client) {
  Server server;
  auto client = moos::test::startClient("dup", server.port());
  {
    ServerSide s = server.accept();
    s.expectHandshake();
    CMOOSMsg poison(MOOS_POISON, "", std::string("A client of this name (\"dup\") already exists"));
    s.send({poison});
    BOOST_REQUIRE(moos::test::waitFor([&] { return client->IsPoisoned(); }));
  }
  BOOST_CHECK(client->GetPoisonReason().find("already exists") != std::string::npos);
  BOOST_CHECK(!client->IsConnected());
  // No further attempt: nothing connects within a few retry intervals.
  server.acceptor.non_blocking(true);
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  boost::system::error_code ec;
  tcp::socket again(server.io);
  server.acceptor.accept(again, ec);
  BOOST_CHECK(ec == asio::error::would_block);
}

BOOST_AUTO_TEST_CASE(garbage_from_the_server_is_survived) {
  Server server;
  std::atomic<int> lost{0};
  auto client = std::make_unique<MOOSAsyncCommClient>();
  client->SetOnDisconnectCallBack([&] { ++lost; });
  MOOSClientOptions o = moos::test::testClientOptions("probe", server.port());
  o.reconnect_interval_s = 0.2;
  client->Run(o);
  ServerSide s = server.accept();
  s.expectHandshake();
  s.welcome(0, "h", "c");
  BOOST_REQUIRE(client->WaitUntilConnected(5));
  // A length prefix of 2 GiB: the client drops the connection and comes back cleanly.
  s.sendRaw(std::string("\xff\xff\xff\x7f", 4) + "garbage");
  BOOST_REQUIRE(moos::test::waitFor([&] { return lost == 1; }));
  ServerSide s2 = server.accept();
  CMOOSMsg hello = s2.expectHandshake();
  BOOST_CHECK_EQUAL(hello.GetString(), "probe");
  s2.welcome(0, "h", "c");
  BOOST_CHECK(client->WaitUntilConnected(5));
  // A well-framed packet whose message is damaged is refused the same way.
  std::string bad =
      moos::wire::encodePacket(std::vector<CMOOSMsg>{CMOOSMsg(MOOS_NOTIFY, "X", 1.0)});
  bad[9] = '\x7f';  // the message's own length field now exceeds the packet
  s2.sendRaw(bad);
  BOOST_REQUIRE(moos::test::waitFor([&] { return lost == 2; }));
  ServerSide s3 = server.accept();
  s3.expectHandshake();
}
