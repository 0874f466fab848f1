// Publish/subscribe through a real MOOSDB process, seen only through the wire: values of
// each type, large binaries, own posts echoed, the type lock, intervals, wildcards by
// variable and by source, current value on REGISTER.
#include <boost/test/unit_test.hpp>

#include <fstream>
#include <sstream>
#include <thread>
#include <unistd.h>
#include <sys/wait.h>
#include "TestProcess.h"
#include "MOOSDBProcess.h"
#include "WireTestClient.h"

using moos::test::MOOSDBProcess;
using moos::test::WireTestClient;

namespace {

auto keyIs(const std::string& key) {
  return [key](const CMOOSMsg& m) { return m.GetKey() == key; };
}

std::vector<CMOOSMsg> only(const std::vector<CMOOSMsg>& mail, const std::string& key) {
  std::vector<CMOOSMsg> out;
  for (const auto& m : mail)
    if (m.GetKey() == key) out.push_back(m);
  return out;
}

// A client that is connected and whose previous requests the DB has processed: the DB
// answers a server request only after everything sent before it.
void sync(WireTestClient& c) {
  c.serverRequest("VAR_SUMMARY");
  c.collect(keyIs("VAR_SUMMARY"), 5);
}

}  // namespace

BOOST_AUTO_TEST_CASE(welcome_fields) {
  MOOSDBProcess db({"--moos_community=alpha"});
  WireTestClient c(db.port());
  CMOOSMsg w = c.handshake("probe");
  BOOST_TEST(w.GetMsgType() == MOOS_WELCOME);
  BOOST_TEST(w.GetString() == "asynchronous");
  BOOST_TEST(w.GetCommunity() == "alpha");
  BOOST_TEST(w.GetSourceAux().rfind("hostname=", 0) == 0u);
  BOOST_TEST(w.GetDouble() < 1.0);  // skew on the same host, no artificial pause
}

BOOST_AUTO_TEST_CASE(double_string_binary_delivered_with_fields_kept) {
  MOOSDBProcess db({"--moos_community=wire"});
  WireTestClient sub(db.port()), pub(db.port());
  sub.handshake("sub");
  pub.handshake("pub");
  sub.registerVar("D");
  sub.registerVar("S");
  sub.registerVar("B");
  sync(sub);
  CMOOSMsg d = pub.makeNotify("D", 3.5);
  d.SetSourceAux("aux-d");
  std::string bytes("\x00\x01\x7f\x80\xff", 5);
  pub.send({d, pub.makeNotify("S", "hello, moos"), pub.makeNotify("B", bytes, 'B')});
  auto mail = sub.collect(keyIs("B"), 5);
  auto gotD = only(mail, "D"), gotS = only(mail, "S"), gotB = only(mail, "B");
  BOOST_REQUIRE_EQUAL(gotD.size(), 1u);
  BOOST_REQUIRE_EQUAL(gotS.size(), 1u);
  BOOST_REQUIRE_EQUAL(gotB.size(), 1u);
  BOOST_TEST(gotD[0].GetDouble() == 3.5);
  BOOST_TEST(gotD[0].GetSourceAux() == "aux-d");
  BOOST_TEST(gotD[0].GetSource() == "pub");
  BOOST_TEST(gotD[0].GetCommunity() == "wire");
  BOOST_TEST(gotD[0].GetMsgID() == d.GetMsgID());  // the publisher's id is kept
  BOOST_TEST(gotD[0].GetTime() == d.GetTime());
  BOOST_TEST(gotS[0].GetString() == "hello, moos");
  BOOST_TEST(gotS[0].IsString());
  BOOST_TEST(gotB[0].IsBinary());
  BOOST_TEST(gotB[0].GetString() == bytes);
}

BOOST_AUTO_TEST_CASE(binary_up_to_16_MiB) {
  MOOSDBProcess db;
  WireTestClient sub(db.port()), pub(db.port());
  sub.handshake("sub");
  pub.handshake("pub");
  sub.registerVar("BIG");
  sync(sub);
  for (size_t size : {size_t(1) << 10, size_t(1) << 20, size_t(16) << 20}) {
    std::string payload(size, '\0');
    for (size_t i = 0; i < size; ++i) payload[i] = static_cast<char>((i * 131) ^ (i >> 8));
    pub.notifyBinary("BIG", payload);
    auto mail = sub.collect(keyIs("BIG"), 20);
    auto got = only(mail, "BIG");
    BOOST_REQUIRE_EQUAL(got.size(), 1u);
    BOOST_TEST(got[0].IsBinary());
    BOOST_TEST(got[0].GetString().size() == size);
    BOOST_TEST((got[0].GetString() == payload));
  }
}

BOOST_AUTO_TEST_CASE(own_posts_echoed_to_subscribed_publisher) {
  MOOSDBProcess db;
  WireTestClient c(db.port());
  c.handshake("self");
  c.registerVar("ECHO");
  c.notify("ECHO", 7.0);
  auto got = only(c.collect(keyIs("ECHO"), 5), "ECHO");
  BOOST_REQUIRE_EQUAL(got.size(), 1u);
  BOOST_TEST(got[0].GetDouble() == 7.0);
  BOOST_TEST(got[0].GetSource() == "self");
}

BOOST_AUTO_TEST_CASE(type_locked_at_first_write) {
  MOOSDBProcess db;
  WireTestClient sub(db.port()), pub(db.port());
  sub.handshake("sub");
  pub.handshake("pub");
  sub.registerVar("T");
  sync(sub);
  pub.notify("T", std::string("text"));
  pub.notify("T", 1.0);                       // double into a string variable: dropped
  pub.notifyBinary("T", std::string("bin"));  // binary is not string either
  pub.notify("T", std::string("last"));
  auto got = only(sub.collect([](const CMOOSMsg& m) { return m.GetString() == "last"; }, 5), "T");
  BOOST_REQUIRE_EQUAL(got.size(), 2u);
  BOOST_TEST(got[0].GetString() == "text");
  BOOST_TEST(got[1].GetString() == "last");
}

BOOST_AUTO_TEST_CASE(current_value_sent_on_register) {
  MOOSDBProcess db;
  WireTestClient pub(db.port()), sub(db.port());
  pub.handshake("pub");
  sub.handshake("sub");
  CMOOSMsg m = pub.makeNotify("EARLY", 11.0);
  pub.send({m});
  sync(pub);
  sub.registerVar("EARLY");
  auto got = only(sub.collect(keyIs("EARLY"), 5), "EARLY");
  BOOST_REQUIRE_EQUAL(got.size(), 1u);
  BOOST_TEST(got[0].GetDouble() == 11.0);
  BOOST_TEST(got[0].GetMsgID() == MOOS_ID_LIBRARY);
  BOOST_TEST(got[0].GetTime() == m.GetTime());
  BOOST_TEST(got[0].GetSource() == "pub");
}

BOOST_AUTO_TEST_CASE(interval_skips_updates) {
  MOOSDBProcess db;
  WireTestClient sub(db.port()), pub(db.port());
  sub.handshake("sub");
  pub.handshake("pub");
  sub.registerVar("FAST", 1.0);
  sync(sub);
  // 50 writes in well under a second: the first is delivered, the rest skipped (not held).
  for (int i = 0; i < 50; ++i) pub.notify("FAST", static_cast<double>(i));
  pub.notify("MARK", 1.0);
  sync(pub);
  sub.registerVar("MARK");
  auto got = only(sub.collect(keyIs("MARK"), 5), "FAST");
  BOOST_REQUIRE_EQUAL(got.size(), 1u);
  BOOST_TEST(got[0].GetDouble() == 0.0);
}

BOOST_AUTO_TEST_CASE(wildcard_by_variable) {
  MOOSDBProcess db;
  WireTestClient sub(db.port()), pub(db.port());
  sub.handshake("sub");
  pub.handshake("pub");
  pub.notify("WA_OLD", 1.0);  // exists before the pattern: current value sent
  sync(pub);
  sub.wildcardRegister("WA_*", "*");
  auto first = only(sub.collect(keyIs("WA_OLD"), 5), "WA_OLD");
  BOOST_TEST(first.size() == 1u);
  pub.notify("WA_NEW", 2.0);  // created after the pattern
  pub.notify("WB_X", 3.0);    // does not match
  pub.notify("WA_END", 4.0);
  auto mail = sub.collect(keyIs("WA_END"), 5);
  BOOST_TEST(only(mail, "WA_NEW").size() == 1u);
  BOOST_TEST(only(mail, "WB_X").empty());
  // '?' matches exactly one character.
  sub.wildcardRegister("Q?", "*");
  sync(sub);  // the pattern is in place before QA is written
  pub.notify("QA", 1.0);
  pub.notify("QAB", 1.0);
  pub.notify("WA_END2", 5.0);
  mail = sub.collect(keyIs("WA_END2"), 5);
  BOOST_TEST(only(mail, "QA").size() == 1u);
  BOOST_TEST(only(mail, "QAB").empty());
}

BOOST_AUTO_TEST_CASE(wildcard_by_source_on_every_write) {
  MOOSDBProcess db;
  WireTestClient sub(db.port()), alice(db.port()), bob(db.port());
  sub.handshake("sub");
  alice.handshake("alice");
  bob.handshake("bob");
  sub.wildcardRegister("*", "ali*");
  sync(sub);
  bob.notify("SHARED", 1.0);  // first written by bob: not for sub
  sync(bob);
  alice.notify("SHARED", 2.0);  // later written by alice: delivered (the original would not)
  alice.notify("A_ONLY", 3.0);
  auto mail = sub.collect(keyIs("A_ONLY"), 5);
  auto shared = only(mail, "SHARED");
  BOOST_REQUIRE_EQUAL(shared.size(), 1u);
  BOOST_TEST(shared[0].GetSource() == "alice");
  BOOST_TEST(only(mail, "A_ONLY").size() == 1u);
}

BOOST_AUTO_TEST_CASE(wildcard_unregister_stops_matches) {
  MOOSDBProcess db;
  WireTestClient sub(db.port()), pub(db.port());
  sub.handshake("sub");
  pub.handshake("pub");
  sub.wildcardRegister("W_*", "*");
  sub.registerVar("STOP");
  sync(sub);
  pub.notify("W_1", 1.0);
  sub.collect(keyIs("W_1"), 5);
  sub.wildcardUnregister("W_*", "*");
  sync(sub);
  pub.notify("W_1", 2.0);
  pub.notify("W_2", 2.0);  // new variable: the filter is gone too
  pub.notify("STOP", 1.0);
  auto mail = sub.collect(keyIs("STOP"), 5);
  BOOST_TEST(only(mail, "W_1").empty());
  BOOST_TEST(only(mail, "W_2").empty());
}

BOOST_AUTO_TEST_CASE(unregister_stops_delivery) {
  MOOSDBProcess db;
  WireTestClient sub(db.port()), pub(db.port());
  sub.handshake("sub");
  pub.handshake("pub");
  sub.registerVar("U");
  sub.registerVar("STOP");
  sync(sub);
  pub.notify("U", 1.0);
  sub.collect(keyIs("U"), 5);
  sub.unregisterVar("U");
  sync(sub);
  pub.notify("U", 2.0);
  pub.notify("STOP", 1.0);
  BOOST_TEST(only(sub.collect(keyIs("STOP"), 5), "U").empty());
}

BOOST_AUTO_TEST_CASE(no_loss_no_reordering) {
  MOOSDBProcess db;
  WireTestClient sub(db.port()), pub(db.port());
  sub.handshake("sub");
  pub.handshake("pub");
  sub.registerVar("SEQ");
  sync(sub);
  const int n = 20000;
  std::vector<CMOOSMsg> batch;
  for (int i = 0; i < n; ++i) {
    batch.push_back(pub.makeNotify("SEQ", static_cast<double>(i)));
    if (batch.size() == 50) {
      pub.send(batch);
      batch.clear();
    }
  }
  auto got =
      only(sub.collect([&](const CMOOSMsg& m) { return m.GetDouble() == n - 1; }, 20), "SEQ");
  BOOST_REQUIRE_EQUAL(got.size(), static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) BOOST_REQUIRE_EQUAL(got[i].GetDouble(), i);
}

namespace {
// User + system CPU seconds a process has used (/proc/<pid>/stat fields 14 and 15).
double cpuSeconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::istringstream fields(stat.substr(stat.rfind(')') + 2));
  std::string f;
  for (int i = 3; i <= 13; ++i) fields >> f;
  double utime = 0, stime = 0;
  fields >> utime >> stime;
  return (utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}
}  // namespace

// --busy_poll_us keeps the loop awake only while traffic flows: delivery is the same, and
// an idle DB goes back to sleep instead of burning a core.
BOOST_AUTO_TEST_CASE(busy_polling_delivers_and_sleeps_when_idle) {
  MOOSDBProcess db({"--busy_poll_us=500"});
  WireTestClient sub(db.port()), pub(db.port());
  sub.handshake("sub");
  pub.handshake("pub");
  sub.registerVar("BP");
  sync(sub);
  for (int i = 0; i < 200; ++i) pub.notify("BP", static_cast<double>(i));
  const auto got =
      only(sub.collect([](const CMOOSMsg& m) { return m.GetKey() == "BP" && m.GetDouble() == 199; },
                       5),
           "BP");
  BOOST_REQUIRE_EQUAL(got.size(), 200u);
  for (size_t i = 0; i < got.size(); ++i) BOOST_TEST(got[i].GetDouble() == static_cast<double>(i));
  // Over a second without traffic, a DB that kept polling would use about a second of CPU.
  const double before = cpuSeconds(db.process().pid());
  std::this_thread::sleep_for(std::chrono::seconds(1));  // the interval measured, not a wait
  BOOST_TEST(cpuSeconds(db.process().pid()) - before < 0.2);
}

BOOST_AUTO_TEST_CASE(bad_busy_poll_value_refused) {
  moos::test::TestProcess bad("MOOSDB", {"--moos_port=0", "--busy_poll_us=soon"});
  const auto status = bad.waitExit(10);
  BOOST_REQUIRE(status);
  BOOST_TEST(WEXITSTATUS(*status) != 0);
  BOOST_TEST(bad.errorOutput().find("bad --busy_poll_us value") != std::string::npos);
}
