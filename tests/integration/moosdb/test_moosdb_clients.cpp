// Client handling of a real MOOSDB process: many clients at once, duplicate names,
// synchronous clients, TIMING echoes, silent-client time-out, time warp, server requests
// and the DB_* variables.
#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>

#include "MBUtils.h"
#include "MOOSDBProcess.h"
#include "MOOSTime.h"
#include "WireCodec.h"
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

void sync(WireTestClient& c) {
  c.serverRequest("VAR_SUMMARY");
  c.collect(keyIs("VAR_SUMMARY"), 5);
}

CMOOSMsg nullMsg(const std::string& name) {
  CMOOSMsg m;
  m.m_cMsgType = MOOS_NULL_MSG;
  m.m_sSrc = name;
  return m;
}

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

BOOST_AUTO_TEST_CASE(hundred_clients_connecting_at_once_welcomed_within_1s) {
  MOOSDBProcess db;
  std::vector<std::unique_ptr<WireTestClient>> clients;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 100; ++i) clients.push_back(std::make_unique<WireTestClient>(db.port()));
  // Every banner and handshake goes out before any welcome is read.
  const std::string banner = moos::wire::banner();
  for (int i = 0; i < 100; ++i) {
    CMOOSMsg hello(MOOS_DATA, "asynchronous", "c" + std::to_string(i), MOOSTime());
    clients[i]->sendRaw(banner + moos::wire::encodePacket(std::vector<CMOOSMsg>{hello}));
  }
  int welcomed = 0;
  for (auto& c : clients) {
    auto p = c->receivePacket(5);
    if (p && !p->empty() && p->front().GetMsgType() == MOOS_WELCOME) ++welcomed;
  }
  BOOST_TEST(welcomed == 100);
  BOOST_TEST(seconds(start) < 1.0);
}

BOOST_AUTO_TEST_CASE(duplicate_name_poisoned_first_keeps_service) {
  MOOSDBProcess db;
  WireTestClient first(db.port()), second(db.port());
  BOOST_TEST(first.handshake("dup").GetMsgType() == MOOS_WELCOME);
  CMOOSMsg k = second.handshake("dup");
  BOOST_TEST(k.GetMsgType() == MOOS_POISON);
  BOOST_TEST(k.GetString() == "A client of this name (\"dup\") already exists");
  BOOST_TEST(second.waitClosed(5));
  first.registerVar("D");
  first.notify("D", 1.0);
  BOOST_TEST(only(first.collect(keyIs("D"), 5), "D").size() == 1u);
  // The name is free again once its holder leaves.
  WireTestClient third(db.port());
  BOOST_TEST(third.handshake("dup2").GetMsgType() == MOOS_WELCOME);
}

BOOST_AUTO_TEST_CASE(name_reusable_after_disconnect) {
  MOOSDBProcess db;
  {
    WireTestClient a(db.port());
    a.handshake("again");
  }
  // The DB notices the close asynchronously; retry until the name is free.
  bool welcomed = false;
  for (int i = 0; i < 100 && !welcomed; ++i) {
    WireTestClient b(db.port());
    welcomed = b.handshake("again").GetMsgType() == MOOS_WELCOME;
  }
  BOOST_TEST(welcomed);
}

BOOST_AUTO_TEST_CASE(synchronous_client_gets_exactly_one_null_led_reply_per_packet) {
  MOOSDBProcess db;
  WireTestClient sync_c(db.port()), pub(db.port());
  BOOST_TEST(sync_c.handshake("syncer", false).GetMsgType() == MOOS_WELCOME);
  pub.handshake("pub");
  CMOOSMsg reg(MOOS_REGISTER, "SV", 0.0, MOOSTime());
  reg.m_sSrc = "syncer";
  sync_c.send({reg});
  auto r1 = sync_c.receivePacket(5);
  BOOST_REQUIRE(r1);
  BOOST_TEST(r1->front().GetMsgType() == MOOS_NULL_MSG);
  BOOST_TEST(std::fabs(r1->front().GetDouble() - MOOSLocalTime()) < 5.0);
  pub.notify("SV", 1.0);
  pub.notify("SV", 2.0);
  sync(pub);
  // Held until asked, then NULL + mail in order + the request's answer.
  CMOOSMsg q(MOOS_SERVER_REQUEST, "VAR_SUMMARY", std::string(), MOOSTime());
  q.m_sSrc = "syncer";
  q.m_nID = MOOS_ID_SERVER_REQUEST;
  sync_c.send({q});
  auto r2 = sync_c.receivePacket(5);
  BOOST_REQUIRE(r2);
  BOOST_REQUIRE_EQUAL(r2->size(), 4u);
  BOOST_TEST((*r2)[0].GetMsgType() == MOOS_NULL_MSG);
  BOOST_TEST((*r2)[1].GetDouble() == 1.0);
  BOOST_TEST((*r2)[2].GetDouble() == 2.0);
  BOOST_TEST((*r2)[3].GetKey() == "VAR_SUMMARY");
  BOOST_TEST((*r2)[3].GetMsgID() == MOOS_ID_SERVER_REQUEST);
  // Idle polling: every NULL packet gets its own reply and nothing more.
  for (int i = 0; i < 5; ++i) sync_c.send({nullMsg("syncer")});
  for (int i = 0; i < 5; ++i) {
    auto r = sync_c.receivePacket(5);
    BOOST_REQUIRE(r);
    BOOST_TEST(r->size() == 1u);
    BOOST_TEST(r->front().GetMsgType() == MOOS_NULL_MSG);
  }
  BOOST_TEST(!sync_c.receivePacket(0.2));
}

BOOST_AUTO_TEST_CASE(timing_echo_and_response_pacing) {
  MOOSDBProcess db({"--response=paced:100"});
  WireTestClient plain(db.port()), paced(db.port());
  plain.handshake("plain");
  paced.handshake("paced");
  CMOOSMsg t = plain.makeTiming();
  plain.send({t});
  auto e = plain.receivePacket(5);
  BOOST_REQUIRE(e);
  BOOST_REQUIRE_EQUAL(e->size(), 1u);
  BOOST_TEST(e->front().GetMsgType() == MOOS_TIMING);
  BOOST_TEST(e->front().GetTime() == t.GetTime());
  BOOST_TEST(std::fabs(e->front().GetDouble() - MOOSLocalTime()) < 5.0);
  BOOST_TEST(e->front().GetDoubleAux() == 0.0);
  paced.timing();
  auto p = paced.receivePacket(5);
  BOOST_REQUIRE(p);
  BOOST_TEST(p->front().GetDoubleAux() == 0.1);
}

BOOST_AUTO_TEST_CASE(mail_pushed_without_the_subscriber_sending_anything) {
  MOOSDBProcess db;
  WireTestClient watcher(db.port());
  watcher.handshake("watcher");
  watcher.registerVar("DB_EVENT");
  watcher.collect(keyIs("DB_EVENT"), 5);  // current value
  WireTestClient other(db.port());
  other.handshake("other");
  // The watcher sends nothing; the DB's own DB_EVENT still arrives at once.
  auto got =
      only(watcher.collect([](const CMOOSMsg& m) { return m.GetString() == "connected=other"; }, 2),
           "DB_EVENT");
  BOOST_REQUIRE(!got.empty());
  BOOST_TEST(got.back().GetString() == "connected=other");
  BOOST_TEST(got.back().GetSource() == "MOOSDB_#1");
}

BOOST_AUTO_TEST_CASE(silent_client_dropped_after_timeout_active_one_kept) {
  MOOSDBProcess db({"--moos_timeout=1"});
  WireTestClient silent(db.port()), active(db.port());
  silent.handshake("silent");
  active.handshake("active");
  active.registerVar("DB_EVENT");
  const auto start = std::chrono::steady_clock::now();
  bool saw_disconnect = false;
  while (seconds(start) < 4 && !saw_disconnect) {
    active.timing();
    for (auto& m : active.collect([](const CMOOSMsg&) { return false; }, 0.3))
      saw_disconnect = saw_disconnect || m.GetString() == "disconnected=silent";
  }
  BOOST_TEST(saw_disconnect);
  BOOST_TEST(silent.waitClosed(1));
  BOOST_TEST(db.process().output().find("\"silent\"") != std::string::npos);
  active.notify("STILL", 1.0);
  active.registerVar("STILL");
  BOOST_TEST(only(active.collect(keyIs("STILL"), 3), "STILL").size() == 1u);
}

BOOST_AUTO_TEST_CASE(time_warp_stamps) {
  MOOSDBProcess db({"--moos_time_warp=10"});
  WireTestClient c(db.port());
  CMOOSMsg w = c.handshake("warped");
  const double unix_now = MOOSRealTime();
  BOOST_TEST(std::fabs(w.GetTime() - 10 * unix_now) < 10.0);
  c.registerVar("DB_TIME");
  auto t = only(c.collect(keyIs("DB_TIME"), 5), "DB_TIME");
  BOOST_REQUIRE(!t.empty());
  BOOST_TEST(std::fabs(t[0].GetDouble() - 10 * MOOSRealTime()) < 30.0);
  // The 2 s refresh is in warped time: several arrive within a real second.
  auto more = only(c.collect([](const CMOOSMsg&) { return false; }, 1.0), "DB_TIME");
  BOOST_TEST(more.size() >= 3u);
}

BOOST_AUTO_TEST_CASE(mission_file_settings) {
  MOOSDBProcess db({}, "ServerPort = 1\nCommunity = fromfile\nMOOSTimeWarp = 2\n");
  WireTestClient c(db.port());  // --moos_port=0 overrides the file's port
  CMOOSMsg w = c.handshake("m");
  BOOST_TEST(w.GetCommunity() == "fromfile");
  BOOST_TEST(std::fabs(w.GetTime() - 2 * MOOSRealTime()) < 5.0);
}

BOOST_AUTO_TEST_CASE(server_requests) {
  MOOSDBProcess db;
  WireTestClient c(db.port());
  c.handshake("req");
  c.notify("R_A", 1.5);
  c.notify("R_B", std::string("bee"));
  c.registerVar("R_A");
  c.collect(keyIs("R_A"), 5);
  c.serverRequest("ALL");
  auto all = c.collect(keyIs("DB_CLIENTS"), 5);  // reverse name order: DB_CLIENTS comes last
  std::vector<std::string> names;
  for (auto& m : all) {
    BOOST_TEST(m.GetMsgID() == MOOS_ID_SERVER_REQUEST);
    names.push_back(m.GetKey());
  }
  BOOST_REQUIRE(names.size() >= 3u);
  BOOST_TEST(names[0] == "R_B");
  BOOST_TEST(names[1] == "R_A");
  BOOST_TEST(std::is_sorted(names.rbegin(), names.rend()));
  BOOST_TEST(all[0].GetString() == "bee");
  BOOST_TEST(all[1].GetDouble() == 1.5);

  c.serverRequest("PROC_SUMMARY");
  auto proc = only(c.collect(keyIs("PROC_SUMMARY"), 5), "PROC_SUMMARY");
  BOOST_REQUIRE_EQUAL(proc.size(), 1u);
  BOOST_TEST(proc[0].GetString() == "req:SUBSCRIBED=,R_A,PUBLISHED=,R_A,R_B");

  c.serverRequest("VAR_SUMMARY");
  auto vs = only(c.collect(keyIs("VAR_SUMMARY"), 5), "VAR_SUMMARY");
  BOOST_REQUIRE_EQUAL(vs.size(), 1u);
  BOOST_TEST(vs[0].GetString().find("R_A,R_B") != std::string::npos);

  // COMMAND messages are ignored: not stored, not forwarded.
  CMOOSMsg cmd(MOOS_COMMAND, "R_CMD", 1.0, MOOSTime());
  cmd.m_sSrc = "req";
  c.send({cmd});
  c.serverRequest("VAR_SUMMARY");
  vs = only(c.collect(keyIs("VAR_SUMMARY"), 5), "VAR_SUMMARY");
  BOOST_REQUIRE_EQUAL(vs.size(), 1u);
  BOOST_TEST(vs[0].GetString().find("R_CMD") == std::string::npos);

  // DB_CLEAR resets values and the type lock; subscriptions stay.
  c.serverRequest("DB_CLEAR");
  c.notify("R_A", std::string("now a string"));
  auto after = only(c.collect(keyIs("R_A"), 5), "R_A");
  BOOST_REQUIRE_EQUAL(after.size(), 1u);
  BOOST_TEST(after[0].GetString() == "now a string");
}

BOOST_AUTO_TEST_CASE(db_variables_formats) {
  MOOSDBProcess db;
  WireTestClient c(db.port());
  c.handshake("watch");
  for (const char* v : {"DB_CLIENTS", "DB_QOS", "DB_RWSUMMARY", "DB_VARSUMMARY", "DB_UPTIME"})
    c.registerVar(v);
  c.timing();
  // Wait for a refresh that already knows us (every 2 s).
  auto mail = c.collect(
      [](const CMOOSMsg& m) { return m.GetKey() == "DB_RWSUMMARY" && !m.GetString().empty(); }, 5);
  std::map<std::string, std::string> last;
  for (auto& m : mail) last[m.GetKey()] = m.IsDouble() ? "" : m.GetString();
  BOOST_TEST(last["DB_CLIENTS"] == "watch,");
  BOOST_TEST(last["DB_RWSUMMARY"] ==
             "watch=DB_CLIENTS:DB_QOS:DB_RWSUMMARY:DB_UPTIME:DB_VARSUMMARY&");
  BOOST_TEST(strBegins(last["DB_QOS"], "watch="));
  BOOST_TEST(strEnds(last["DB_QOS"], ","));
  const std::string& vs = last["DB_VARSUMMARY"];
  BOOST_TEST(vs.find("DB_CLIENTS           ") != std::string::npos);
  BOOST_TEST(vs.find(" MOOSDB_#1            ") != std::string::npos);
  BOOST_TEST(vs.find("Hz S  ") != std::string::npos);
}
