// Item 4 of issue 2: the MOOSDB survives every kind of bad peer by closing that connection
// with a log line saying why, while a healthy publisher/subscriber pair keeps its service.
#include <boost/test/unit_test.hpp>
#include <chrono>
#include <fstream>
#include <memory>
#include <thread>

#include "MOOSDBProcess.h"
#include "MOOSTime.h"
#include "WireCodec.h"
#include "WireTestClient.h"

using moos::test::MOOSDBProcess;
using moos::test::WireTestClient;

namespace {

// A publisher and a subscriber that prove the DB still serves others.
struct HealthyPair {
  explicit HealthyPair(int port) : pub(port), sub(port) {
    pub.handshake("healthy_pub");
    sub.handshake("healthy_sub");
    sub.registerVar("HEALTH");
  }
  bool served(double value) {
    pub.notify("HEALTH", value);
    for (auto& m : sub.collect([&](const CMOOSMsg& m) { return m.GetDouble() == value; }, 5))
      if (m.GetKey() == "HEALTH" && m.GetDouble() == value) return true;
    return false;
  }
  WireTestClient pub, sub;
};

std::string le32(int32_t v) {
  std::string s(4, '\0');
  for (int i = 0; i < 4; ++i)
    s[i] = static_cast<char>((static_cast<uint32_t>(v) >> (8 * i)) & 0xff);
  return s;
}

std::string handshakePacket(const std::string& name) {
  CMOOSMsg hello(MOOS_DATA, "asynchronous", name, MOOSTime());
  return moos::wire::encodePacket(std::vector<CMOOSMsg>{hello});
}

long rssKiB(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

}  // namespace

BOOST_AUTO_TEST_CASE(wrong_banner_closed_without_reply) {
  MOOSDBProcess db;
  HealthyPair ok(db.port());
  WireTestClient bad(db.port());
  std::string old = "ELKS CAN'T DANCE 30/7/10";
  old.resize(32, '\0');
  bad.sendRaw(old + handshakePacket("old"));
  BOOST_TEST(!bad.receivePacket(5));
  BOOST_TEST(bad.closed());
  BOOST_TEST(db.process().waitForOutput("wrong protocol banner", 5));
  BOOST_TEST(ok.served(1));
}

BOOST_AUTO_TEST_CASE(lowercase_banner_accepted) {
  MOOSDBProcess db;
  WireTestClient c(db.port());
  std::string lower = "elks can't dance 2/8/10";
  lower.resize(32, '\0');
  c.sendRaw(lower + handshakePacket("lower"));
  auto w = c.receivePacket(5);
  BOOST_REQUIRE(w);
  BOOST_TEST(w->front().GetMsgType() == MOOS_WELCOME);
}

BOOST_AUTO_TEST_CASE(banner_split_across_segments_accepted) {
  MOOSDBProcess db;
  WireTestClient c(db.port());
  const std::string b = moos::wire::banner();
  c.sendRaw(b.substr(0, 7));
  // The pause only makes the split land in separate segments; nothing waits on it.
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  c.sendRaw(b.substr(7, 20));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  c.sendRaw(b.substr(27) + handshakePacket("split"));
  auto w = c.receivePacket(5);
  BOOST_REQUIRE(w);
  BOOST_TEST(w->front().GetMsgType() == MOOS_WELCOME);
}

BOOST_AUTO_TEST_CASE(huge_and_negative_length_prefixes) {
  MOOSDBProcess db;
  HealthyPair ok(db.port());
  int n = 0;
  for (int32_t len : {0x7fffffff, int32_t(0x80000000), -1, 0, 8}) {
    WireTestClient bad(db.port());
    BOOST_TEST(bad.handshake("len" + std::to_string(n++)).GetMsgType() == MOOS_WELCOME);
    bad.sendRaw(le32(len) + std::string(64, 'x'));
    BOOST_TEST(bad.waitClosed(5));
    BOOST_TEST(ok.served(n));
  }
  // Also before the handshake, in place of the handshake packet.
  WireTestClient early(db.port());
  early.sendRaw(moos::wire::banner() + le32(-5));
  BOOST_TEST(early.waitClosed(5));
  BOOST_TEST(db.process().waitForOutput("below the 9-byte minimum", 5));
  BOOST_TEST(db.process().waitForOutput("exceeds the limit", 5));
  BOOST_TEST(ok.served(100));
}

BOOST_AUTO_TEST_CASE(truncated_packets) {
  MOOSDBProcess db;
  HealthyPair ok(db.port());
  {
    // Half a handshake, then gone.
    WireTestClient bad(db.port());
    const std::string h = handshakePacket("trunc0");
    bad.sendRaw(moos::wire::banner() + h.substr(0, h.size() / 2));
  }
  {
    // Half a NOTIFY after a good handshake, then gone.
    WireTestClient bad(db.port());
    bad.handshake("trunc1");
    const std::string p =
        moos::wire::encodePacket(std::vector<CMOOSMsg>{bad.makeNotify("HEALTH", 99.0)});
    bad.sendRaw(p.substr(0, p.size() - 5));
  }
  {
    // Most of a 1 MiB binary NOTIFY, whose value the DB reads straight into its store's
    // buffer, then gone: nothing of it may be stored or forwarded.
    WireTestClient bad(db.port());
    bad.handshake("trunc2");
    const std::string p = moos::wire::encodePacket(
        std::vector<CMOOSMsg>{bad.makeNotify("HALF", std::string(1 << 20, 'h'), 'B')});
    bad.sendRaw(p.substr(0, p.size() - 1000));
  }
  BOOST_TEST(db.process().waitForOutput("\"trunc1\" (127.0.0.1", 5));
  BOOST_TEST(db.process().waitForOutput("\"trunc2\" (127.0.0.1", 5));
  BOOST_TEST(ok.served(1));
  WireTestClient late(db.port());
  late.handshake("late");
  late.serverRequest("ALL");  // lists every variable, DB_CLIENTS last
  const auto all = late.collect([](const CMOOSMsg& m) { return m.GetKey() == "DB_CLIENTS"; }, 5);
  BOOST_REQUIRE(!all.empty());
  for (const CMOOSMsg& m : all)
    if (m.GetKey() == "HALF") BOOST_TEST(m.GetString().empty());
  // A partial packet left hanging is a silent client: dropped at the time-out, not earlier.
  WireTestClient hang(db.port());
  hang.handshake("hang");
  hang.sendRaw(le32(1000) + std::string(10, 'x'));
  BOOST_TEST(ok.served(2));
}

BOOST_AUTO_TEST_CASE(garbage_after_handshake) {
  MOOSDBProcess db;
  HealthyPair ok(db.port());
  WireTestClient bad(db.port());
  bad.handshake("garbage");
  std::string junk;
  for (int i = 0; i < 4096; ++i) junk += static_cast<char>((i * 7919) & 0xff);
  bad.sendRaw(junk);
  BOOST_TEST(bad.waitClosed(5));
  // A well-framed packet whose inside is damaged (message length beyond the packet).
  WireTestClient bad2(db.port());
  bad2.handshake("garbage2");
  std::string p = moos::wire::encodePacket(std::vector<CMOOSMsg>{bad2.makeNotify("X", 1.0)});
  p.replace(9, 4, le32(100000));
  bad2.sendRaw(p);
  BOOST_TEST(bad2.waitClosed(5));
  BOOST_TEST(db.process().waitForOutput("undecodable packet", 5));
  BOOST_TEST(ok.served(1));
}

BOOST_AUTO_TEST_CASE(silent_connections_do_not_lock_out_others) {
  MOOSDBProcess db({"--moos_timeout=2"});
  std::vector<std::unique_ptr<WireTestClient>> silent;
  for (int i = 0; i < 50; ++i) silent.push_back(std::make_unique<WireTestClient>(db.port()));
  // New clients are served at once while 50 connections say nothing.
  const auto start = std::chrono::steady_clock::now();
  HealthyPair ok(db.port());
  BOOST_TEST(ok.served(1));
  BOOST_TEST(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 1.0);
  // ... and the silent ones are closed at the time-out, while the pair's heartbeats keep
  // it connected.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(6);
  size_t closed = 0;
  while (closed < silent.size() && std::chrono::steady_clock::now() < deadline) {
    ok.pub.timing();
    ok.sub.timing();
    ok.pub.receivePacket(0.1);
    ok.sub.receivePacket(0.1);
    closed = 0;
    for (auto& s : silent) closed += s->waitClosed(0.01);
  }
  BOOST_TEST(closed == silent.size());
  BOOST_TEST(db.process().waitForOutput("no banner within the handshake time-out", 1));
  BOOST_TEST(ok.served(2));
}

BOOST_AUTO_TEST_CASE(oversized_message_refused) {
  MOOSDBProcess db({"--max_message_size=1M"});
  HealthyPair ok(db.port());
  WireTestClient big(db.port());
  big.handshake("big");
  big.notifyBinary("BIG", std::string(2 << 20, 'b'));
  BOOST_TEST(big.waitClosed(5));
  BOOST_TEST(db.process().waitForOutput("exceeds the limit", 5));
  BOOST_TEST(ok.served(1));
  // Just under the limit is fine.
  WireTestClient fits(db.port());
  fits.handshake("fits");
  fits.registerVar("FITS");
  fits.notifyBinary("FITS", std::string((1 << 20) - 100, 'f'));
  bool got = false;
  for (auto& m : fits.collect([](const CMOOSMsg& m) { return m.GetKey() == "FITS"; }, 5))
    got = got || m.GetKey() == "FITS";
  BOOST_TEST(got);
}

BOOST_AUTO_TEST_CASE(stalled_reader_cut_off_memory_bounded) {
  MOOSDBProcess db({"--max_client_queue=2M"});
  HealthyPair ok(db.port());
  WireTestClient watcher(db.port());
  watcher.handshake("watcher");
  watcher.registerVar("DB_EVENT");
  WireTestClient stalled(db.port());
  stalled.setReceiveBuffer(4096);
  stalled.handshake("stalled");
  stalled.registerVar("FLOOD");
  ok.sub.registerVar("FLOOD");
  // 1000 messages/s of 16 KiB (48 MiB in all) at the two subscribers; the stalled one never
  // reads, the healthy one reads everything on its own thread.
  const std::string payload(16 << 10, 'f');
  const pid_t pid = db.process().pid();
  const int total = 3000;
  size_t healthy_got = 0;
  std::thread reader([&] {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (healthy_got < static_cast<size_t>(total) && std::chrono::steady_clock::now() < until)
      if (auto p = ok.sub.receivePacket(1))
        for (auto& m : *p) healthy_got += m.GetKey() == "FLOOD";
  });
  long peak = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < total; ++i) {
    std::this_thread::sleep_until(t0 + std::chrono::milliseconds(i));  // the publish rate
    ok.pub.send({ok.pub.makeNotify("FLOOD", payload, 'B')});
    if (i % 64 == 0) peak = std::max(peak, rssKiB(pid));
  }
  reader.join();
  BOOST_TEST(healthy_got == static_cast<size_t>(total));
  bool cut = false;
  for (auto& m : watcher.collect(
           [](const CMOOSMsg& m) { return m.GetString() == "disconnected=stalled"; }, 5))
    cut = cut || m.GetString() == "disconnected=stalled";
  BOOST_TEST(cut);
  BOOST_TEST(db.process().output().find("outbound queue over its bound") != std::string::npos);
  BOOST_TEST(peak < 100 * 1024);  // KiB: well below the 48 MiB that went through
  BOOST_TEST(ok.served(1));
}
