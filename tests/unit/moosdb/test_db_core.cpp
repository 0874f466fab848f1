// DBCore without sockets: admission, delivery, type lock, intervals, wildcard filters,
// server requests, the DB_* variables, synchronous replies and the queue bound, all on a
// fake clock.
#include <boost/test/unit_test.hpp>

#include "DBCore.h"
#include "DecodedMail.h"
#include "WireCodec.h"

using namespace moos::db;

namespace {

struct Fixture {
  double clock = 1000.0;
  std::vector<std::string> logs;
  std::unique_ptr<DBCore> db;

  explicit Fixture(size_t max_queue = 32u << 20, const std::string& response = "") {
    DBCoreOptions o;
    o.community = "test";
    o.hostname = "box";
    o.max_client_queue = max_queue;
    std::string error;
    if (!response.empty()) BOOST_REQUIRE(o.response.parse(response, error));
    o.clock = [this] { return clock; };
    o.log = [this](const std::string& l) { logs.push_back(l); };
    db = std::make_unique<DBCore>(std::move(o));
  }

  ClientId connect(const std::string& name, bool async = true) {
    CMOOSMsg hello(MOOS_DATA, async ? "asynchronous" : "", name, clock - 0.25);
    auto a = db->admit({hello});
    BOOST_REQUIRE_MESSAGE(a.id != 0, a.refusal);
    auto welcome = take(a.id);
    BOOST_REQUIRE(!welcome.empty());
    BOOST_TEST(welcome.front().GetMsgType() == MOOS_WELCOME);
    return a.id;
  }

  // Every message the client is owed, packet boundaries dropped.
  std::vector<CMOOSMsg> take(ClientId id) { return takeMail(*db, id); }

  std::vector<CMOOSMsg> takeKey(ClientId id, const std::string& key) {
    std::vector<CMOOSMsg> out;
    for (auto& m : take(id))
      if (m.GetKey() == key) out.push_back(m);
    return out;
  }

  void send(ClientId id, std::vector<CMOOSMsg> msgs) { db->handlePacket(id, msgs); }

  CMOOSMsg notify(const std::string& src, const std::string& key, double v) {
    CMOOSMsg m(MOOS_NOTIFY, key, v, clock);
    m.m_sSrc = src;
    return m;
  }
  CMOOSMsg notify(const std::string& src, const std::string& key, const std::string& v,
                  char type = MOOS_STRING) {
    CMOOSMsg m(MOOS_NOTIFY, key, v, clock);
    m.m_cDataType = type;
    m.m_sSrc = src;
    return m;
  }
  CMOOSMsg reg(const std::string& src, const std::string& key, double interval = 0) {
    CMOOSMsg m(MOOS_REGISTER, key, interval, clock);
    m.m_sSrc = src;
    return m;
  }
  CMOOSMsg wild(char type, const std::string& src, const std::string& app, const std::string& var,
                double interval = 0) {
    CMOOSMsg m(type, src,
               "AppPattern=" + app + ",VarPattern=" + var + ",Interval=" + std::to_string(interval),
               clock);
    m.m_sSrc = src;
    return m;
  }
  CMOOSMsg request(const std::string& src, const std::string& what) {
    CMOOSMsg m(MOOS_SERVER_REQUEST, what, std::string(), clock);
    m.m_sSrc = src;
    m.m_nID = MOOS_ID_SERVER_REQUEST;
    return m;
  }
};

}  // namespace

BOOST_AUTO_TEST_CASE(welcome_and_refusals) {
  Fixture f;
  CMOOSMsg hello(MOOS_DATA, "asynchronous", std::string("a"), f.clock - 0.25);
  auto a = f.db->admit({hello});
  BOOST_REQUIRE(a.id);
  auto w = f.take(a.id);
  BOOST_REQUIRE_EQUAL(w.size(), 1u);
  BOOST_TEST(w[0].GetString() == "asynchronous");
  BOOST_TEST(w[0].GetCommunity() == "test");
  BOOST_TEST(w[0].GetSourceAux() == "hostname=box");
  BOOST_TEST(w[0].GetDouble() == 0.25);
  BOOST_TEST(w[0].GetTime() == f.clock);

  auto dup = f.db->admit({hello});
  BOOST_TEST(dup.id == 0u);
  BOOST_TEST(dup.refusal == "A client of this name (\"a\") already exists");
  std::vector<CMOOSMsg> poison;
  std::string why;
  BOOST_REQUIRE(moos::wire::decodePacket(dup.poison_packet, poison, why));
  BOOST_TEST(poison[0].GetMsgType() == MOOS_POISON);
  BOOST_TEST(poison[0].GetString() == dup.refusal);

  BOOST_TEST(f.db->admit({}).id == 0u);
  BOOST_TEST(f.db->admit({CMOOSMsg(MOOS_DATA, "", std::string(), 0.0)}).id == 0u);

  f.db->disconnect(a.id);
  BOOST_TEST(f.db->admit({hello}).id != 0u);  // the name is free again
}

BOOST_AUTO_TEST_CASE(notify_forwarded_with_community_and_echoed) {
  Fixture f;
  auto a = f.connect("a"), b = f.connect("b");
  f.send(b, {f.reg("b", "X")});
  f.send(a, {f.reg("a", "X")});
  CMOOSMsg m = f.notify("a", "X", 2.5);
  m.m_nID = 17;
  m.SetSourceAux("aux");
  m.SetDoubleAux(9);
  f.send(a, {m});
  for (ClientId id : {a, b}) {
    auto got = f.takeKey(id, "X");
    BOOST_REQUIRE_EQUAL(got.size(), 1u);
    BOOST_TEST(got[0].GetMsgID() == 17);
    BOOST_TEST(got[0].GetCommunity() == "test");
    BOOST_TEST(got[0].GetSourceAux() == "aux");
    BOOST_TEST(got[0].GetDoubleAux() == 9.0);
    BOOST_TEST(got[0].GetDouble() == 2.5);
  }
  // A community already set (a bridge) is kept.
  CMOOSMsg bridged = f.notify("a", "X", 3.0);
  bridged.m_sOriginatingCommunity = "other";
  f.send(a, {bridged});
  BOOST_TEST(f.takeKey(b, "X")[0].GetCommunity() == "other");
}

BOOST_AUTO_TEST_CASE(type_lock_and_reset_by_db_clear) {
  Fixture f;
  auto a = f.connect("a");
  f.send(a, {f.reg("a", "T")});
  f.send(a, {f.notify("a", "T", "s"), f.notify("a", "T", 1.0), f.notify("a", "T", "b", 'B')});
  auto got = f.takeKey(a, "T");
  BOOST_REQUIRE_EQUAL(got.size(), 1u);
  BOOST_TEST(got[0].GetString() == "s");
  BOOST_TEST(f.logs.size() == 1u);  // one warning per variable, not one per write
  f.send(a, {f.request("a", "DB_CLEAR")});
  f.send(a, {f.notify("a", "T", 4.0)});
  got = f.takeKey(a, "T");
  BOOST_REQUIRE_EQUAL(got.size(), 1u);
  BOOST_TEST(got[0].GetDouble() == 4.0);
}

BOOST_AUTO_TEST_CASE(register_sends_current_value_and_interval_skips) {
  Fixture f;
  auto a = f.connect("a"), b = f.connect("b");
  CMOOSMsg first = f.notify("a", "V", 1.0);
  first.m_nID = 5;
  first.SetDoubleAux(7);
  f.send(a, {first});
  f.clock += 0.1;
  f.send(b, {f.reg("b", "V", 1.0)});
  auto cur = f.takeKey(b, "V");
  BOOST_REQUIRE_EQUAL(cur.size(), 1u);
  BOOST_TEST(cur[0].GetMsgID() == MOOS_ID_LIBRARY);
  BOOST_TEST(cur[0].GetDoubleAux() == -1.0);
  BOOST_TEST(cur[0].GetTime() == first.GetTime());
  // Within the interval of the current-value delivery: skipped, and never sent later.
  f.clock += 0.5;
  f.send(a, {f.notify("a", "V", 2.0)});
  BOOST_TEST(f.takeKey(b, "V").empty());
  f.clock += 0.6;
  f.send(a, {f.notify("a", "V", 3.0)});
  auto later = f.takeKey(b, "V");
  BOOST_REQUIRE_EQUAL(later.size(), 1u);
  BOOST_TEST(later[0].GetDouble() == 3.0);
  // Negative intervals behave like 0.
  f.send(b, {f.reg("b", "V", -3)});
  f.take(b);
  f.send(a, {f.notify("a", "V", 4.0), f.notify("a", "V", 5.0)});
  BOOST_TEST(f.takeKey(b, "V").size() == 2u);
}

BOOST_AUTO_TEST_CASE(unregister) {
  Fixture f;
  auto a = f.connect("a");
  f.send(a, {f.reg("a", "U")});
  CMOOSMsg u(MOOS_UNREGISTER, "U", 0.0, f.clock);
  u.m_sSrc = "a";
  f.send(a, {u, f.notify("a", "U", 1.0)});
  BOOST_TEST(f.takeKey(a, "U").empty());
}

BOOST_AUTO_TEST_CASE(wildcard_filters_tested_on_every_write) {
  Fixture f;
  auto sub = f.connect("sub"), a = f.connect("alpha"), b = f.connect("beta");
  f.send(b, {f.notify("beta", "P_1", 1.0)});
  f.send(sub, {f.wild(MOOS_WILDCARD_REGISTER, "sub", "alp*", "P_*")});
  BOOST_TEST(f.takeKey(sub, "P_1").empty());   // last writer beta does not match
  f.send(a, {f.notify("alpha", "P_1", 2.0)});  // the original would never deliver this
  f.send(b, {f.notify("beta", "P_1", 3.0)});   // by beta: not for the filter
  f.send(a, {f.notify("alpha", "P_2", 4.0), f.notify("alpha", "Q_1", 5.0)});
  auto mail = f.take(sub);
  std::vector<double> values;
  for (auto& m : mail)
    if (m.GetKey().rfind("P_", 0) == 0 || m.GetKey() == "Q_1") values.push_back(m.GetDouble());
  BOOST_TEST(values == std::vector<double>({2.0, 4.0}), boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(wildcard_register_sends_existing_in_name_order_and_unregister_removes) {
  Fixture f;
  auto sub = f.connect("sub"), a = f.connect("a");
  f.send(a, {f.notify("a", "W_B", 2.0), f.notify("a", "W_A", 1.0)});
  f.send(sub, {f.wild(MOOS_WILDCARD_REGISTER, "sub", "*", "W_?")});
  auto cur = f.take(sub);
  BOOST_REQUIRE_EQUAL(cur.size(), 2u);
  BOOST_TEST(cur[0].GetKey() == "W_A");
  BOOST_TEST(cur[1].GetKey() == "W_B");
  f.send(sub, {f.wild(MOOS_WILDCARD_UNREGISTER, "sub", "*", "W_?")});
  f.send(a, {f.notify("a", "W_A", 3.0), f.notify("a", "W_C", 4.0)});
  BOOST_TEST(f.take(sub).empty());
}

// What the original does (spec §7.3, §7.5, vectors 03 and 07): a wildcard registration
// subscribes every existing match and sends its current value with the stamp it was
// posted with; a later REGISTER of one of them sends it again, old stamp and all. The
// original's pLogger registers each variable by name and re-registers them all when a new
// one appears, which is why its logs repeat old values (../shared/fixtures/logs/README.md).
BOOST_AUTO_TEST_CASE(wildcard_and_later_register_both_send_the_old_value_with_its_stamp) {
  Fixture f;
  auto sub = f.connect("sub"), a = f.connect("a");
  const double posted_at = f.clock;
  f.send(a, {f.notify("a", "OLD", 7.0)});
  f.clock += 30;
  f.send(sub, {f.wild(MOOS_WILDCARD_REGISTER, "sub", "*", "*")});
  auto first = f.takeKey(sub, "OLD");
  BOOST_REQUIRE_EQUAL(first.size(), 1u);
  BOOST_TEST(first[0].GetTime() == posted_at);
  BOOST_TEST(first[0].GetMsgID() == MOOS_ID_LIBRARY);
  BOOST_TEST(first[0].GetDouble() == 7.0);
  f.clock += 30;
  f.send(sub, {f.reg("sub", "OLD")});
  auto again = f.takeKey(sub, "OLD");
  BOOST_REQUIRE_EQUAL(again.size(), 1u);
  BOOST_TEST(again[0].GetTime() == posted_at);
  f.send(a, {f.notify("a", "OLD", 8.0)});  // subscribed both ways, delivered once
  BOOST_TEST(f.takeKey(sub, "OLD").size() == 1u);
}

BOOST_AUTO_TEST_CASE(wildcard_interval) {
  Fixture f;
  auto sub = f.connect("sub"), a = f.connect("a");
  f.send(sub, {f.wild(MOOS_WILDCARD_REGISTER, "sub", "*", "I_*", 1.0)});
  for (int i = 0; i < 5; ++i) {
    f.send(a, {f.notify("a", "I_X", static_cast<double>(i))});
    f.clock += 0.3;
  }
  auto got = f.takeKey(sub, "I_X");
  BOOST_REQUIRE_EQUAL(got.size(), 2u);  // t=0 and t=1.2
  BOOST_TEST(got[1].GetDouble() == 4.0);
}

BOOST_AUTO_TEST_CASE(timing_echo_leads_its_packet) {
  Fixture f(32u << 20, "a:250");
  auto a = f.connect("a");
  f.send(a, {f.reg("a", "X")});
  CMOOSMsg t(MOOS_TIMING, "_async_timing", 0.0, f.clock - 0.002);
  f.send(a, {f.notify("a", "X", 1.0)});
  f.send(a, {t, f.notify("a", "X", 2.0)});
  std::string bytes;
  std::vector<ClientId> dirty;
  f.db->takeDirty(dirty);
  f.db->takeReady(a, bytes);
  // Two packets: [X=1] and [TIMING echo, X=2].
  std::vector<CMOOSMsg> p1, p2;
  std::string why;
  uint32_t len1 = 0;
  moos::wire::framePacket(bytes, 1u << 30, len1, why);
  BOOST_REQUIRE(moos::wire::decodePacket(std::string_view(bytes).substr(0, len1), p1, why));
  BOOST_REQUIRE(moos::wire::decodePacket(std::string_view(bytes).substr(len1), p2, why));
  BOOST_REQUIRE_EQUAL(p1.size(), 1u);
  BOOST_REQUIRE_EQUAL(p2.size(), 2u);
  BOOST_TEST(p2[0].GetMsgType() == MOOS_TIMING);
  BOOST_TEST(p2[0].GetDouble() == f.clock);
  BOOST_TEST(p2[0].GetDoubleAux() == 0.25);
  BOOST_TEST(p2[0].GetTime() == t.GetTime());
  BOOST_TEST(p2[1].GetDouble() == 2.0);
}

BOOST_AUTO_TEST_CASE(synchronous_replies) {
  Fixture f;
  auto s = f.connect("s", false), a = f.connect("a");
  f.send(s, {f.reg("s", "X")});
  auto r1 = f.take(s);
  BOOST_REQUIRE_EQUAL(r1.size(), 1u);
  BOOST_TEST(r1[0].GetMsgType() == MOOS_NULL_MSG);
  f.send(a, {f.notify("a", "X", 1.0)});
  BOOST_TEST(f.take(s).empty());  // held until the client asks
  f.clock += 1;
  CMOOSMsg null_msg;
  null_msg.m_cMsgType = MOOS_NULL_MSG;
  f.send(s, {null_msg, f.request("s", "VAR_SUMMARY")});
  auto r2 = f.take(s);
  BOOST_REQUIRE_EQUAL(r2.size(), 3u);
  BOOST_TEST(r2[0].GetMsgType() == MOOS_NULL_MSG);
  BOOST_TEST(r2[0].GetDouble() == f.clock);
  BOOST_TEST(r2[1].GetKey() == "X");
  BOOST_TEST(r2[2].GetKey() == "VAR_SUMMARY");
  f.send(s, {null_msg});
  f.send(s, {null_msg});
  BOOST_TEST(f.take(s).size() == 2u);  // two packets, two NULL-only replies
}

BOOST_AUTO_TEST_CASE(all_request) {
  Fixture f;
  auto a = f.connect("a");
  f.send(a, {f.notify("a", "A_D", 1.5), f.notify("a", "A_S", "s")});
  f.send(a, {f.reg("a", "A_NEVER")});
  f.take(a);
  f.send(a, {f.request("a", "ALL")});
  auto all = f.take(a);
  BOOST_REQUIRE(all.size() >= 3u);
  // Reverse name order: the A_ variables come after every DB_ one.
  const size_t n = all.size();
  BOOST_TEST(all[n - 3].GetKey() == "A_S");
  BOOST_TEST(all[n - 2].GetKey() == "A_NEVER");
  BOOST_TEST(all[n - 2].GetType() == MOOS_NOT_SET);
  BOOST_TEST(all[n - 1].GetKey() == "A_D");
  BOOST_TEST(all[n - 1].GetDouble() == 1.5);
  BOOST_TEST(all[n - 1].GetMsgID() == MOOS_ID_SERVER_REQUEST);
  BOOST_TEST(all[n - 1].GetTime() == 0.0);  // written time relative to the DB start
}

BOOST_AUTO_TEST_CASE(proc_and_var_summary) {
  Fixture f;
  auto a = f.connect("a");
  f.send(a, {f.reg("a", "Q_X"), f.notify("a", "Q_W1", 1.0), f.notify("a", "Q_X", 1.0)});
  f.take(a);
  f.send(a, {f.request("a", "PROC_SUMMARY")});
  auto p = f.take(a);
  BOOST_REQUIRE_EQUAL(p.size(), 1u);
  BOOST_TEST(p[0].GetString() == "a:SUBSCRIBED=,Q_X,PUBLISHED=,Q_W1,Q_X");
  BOOST_TEST(p[0].GetSource() == "MOOSDB_test");
  f.send(a, {f.request("a", "VAR_SUMMARY")});
  auto v = f.take(a);
  BOOST_REQUIRE_EQUAL(v.size(), 1u);
  BOOST_TEST(v[0].GetString() ==
             "DB_CLIENTS,DB_EVENT,DB_QOS,DB_RWSUMMARY,DB_TIME,DB_UPTIME,DB_VARSUMMARY,Q_W1,Q_X");
}

BOOST_AUTO_TEST_CASE(status_variables) {
  Fixture f;
  auto w = f.connect("watch"), s = f.connect("sync", false);
  f.send(w, {f.reg("watch", "DB_CLIENTS"), f.reg("watch", "DB_QOS"), f.reg("watch", "DB_RWSUMMARY"),
             f.reg("watch", "DB_VARSUMMARY"), f.reg("watch", "DB_UPTIME"),
             f.reg("watch", "DB_EVENT")});
  f.take(w);
  f.take(s);
  f.clock += 2;
  f.db->publishStatus();
  std::map<std::string, CMOOSMsg> last;
  for (auto& m : f.take(w)) last[m.GetKey()] = m;
  BOOST_TEST(last["DB_CLIENTS"].GetString() == "sync,watch,");
  BOOST_TEST(last["DB_UPTIME"].GetDouble() == 2.0);
  BOOST_TEST(last["DB_QOS"].GetString() == "sync=0:0:1e+09:0,watch=0:0:1e+09:0,");
  BOOST_TEST(last["DB_RWSUMMARY"].GetString() ==
             "sync=&,watch=DB_CLIENTS:DB_EVENT:DB_QOS:DB_RWSUMMARY:DB_UPTIME:DB_VARSUMMARY&");
  BOOST_TEST(last["DB_CLIENTS"].GetSource() == "MOOSDB_test");
  const std::string vs = last["DB_VARSUMMARY"].GetString();
  BOOST_TEST(vs.find("DB_UPTIME            ") == vs.find("DB_UPTIME"));
  BOOST_TEST(vs.find(" MOOSDB_test          0.2 Hz D  2.0\n") != std::string::npos, vs);
  f.db->disconnect(s);
  auto ev = f.takeKey(w, "DB_EVENT");
  BOOST_REQUIRE_EQUAL(ev.size(), 1u);
  BOOST_TEST(ev[0].GetString() == "disconnected=sync");
}

BOOST_AUTO_TEST_CASE(qos_from_timing) {
  Fixture f;
  auto a = f.connect("a");
  for (int i = 0; i < 5; ++i) {
    CMOOSMsg t(MOOS_TIMING, "_async_timing", 0.0, f.clock - 0.004);
    f.send(a, {t});
  }
  f.send(a, {f.reg("a", "DB_QOS")});
  f.take(a);
  f.db->publishStatus();
  auto q = f.takeKey(a, "DB_QOS");
  BOOST_REQUIRE_EQUAL(q.size(), 1u);
  const std::string v = q[0].GetString();
  BOOST_TEST(v.rfind("a=4:4:4:4,", 0) == 0u, v);
}

BOOST_AUTO_TEST_CASE(queue_bound_cuts_off_only_the_slow_client) {
  Fixture f(10000);
  auto slow = f.connect("slow"), fast = f.connect("fast"), pub = f.connect("pub");
  f.send(slow, {f.reg("slow", "B")});
  f.send(fast, {f.reg("fast", "B")});
  const std::string payload(3000, 'x');
  std::vector<std::pair<ClientId, std::string>> cut;
  for (int i = 0; i < 10; ++i) {
    f.send(pub, {f.notify("pub", "B", payload, 'B')});
    f.take(fast);  // the fast one drains its queue every time
    f.db->takeCutOff(cut);
  }
  BOOST_REQUIRE_EQUAL(cut.size(), 1u);
  BOOST_TEST(cut[0].first == slow);
  // A single message larger than the bound still fits an empty queue.
  f.send(pub, {f.notify("pub", "B", std::string(50000, 'y'), 'B')});
  BOOST_TEST(f.takeKey(fast, "B").size() == 1u);
}

BOOST_AUTO_TEST_CASE(response_policy_wildcards_first) {
  ResponsePolicy p;
  std::string error;
  BOOST_REQUIRE(p.parse("w2:100,w*:50,30", error));
  BOOST_TEST(p.secondsFor("w2") == 0.05);  // the wildcard entry wins, as in the original
  BOOST_TEST(p.secondsFor("other") == 0.03);
  BOOST_TEST(!p.parse("x:abc", error));
}

BOOST_AUTO_TEST_CASE(large_values_shared_by_every_reader) {
  Fixture f;
  auto pub = f.connect("pub"), s1 = f.connect("s1"), s2 = f.connect("s2", false);
  f.send(s1, {f.reg("s1", "BIG")});
  f.send(s2, {f.reg("s2", "BIG")});
  f.take(s2);
  std::string value(DBCore::kShareValuesFrom + 1000, '\0');
  for (size_t i = 0; i < value.size(); ++i) value[i] = static_cast<char>(i * 7);
  f.send(pub, {f.notify("pub", "BIG", value, MOOS_BINARY_STRING)});
  auto a = f.takeKey(s1, "BIG");
  BOOST_REQUIRE_EQUAL(a.size(), 1u);
  BOOST_TEST((a[0].GetString() == value));
  CMOOSMsg null_msg;
  null_msg.m_cMsgType = MOOS_NULL_MSG;
  f.send(s2, {null_msg});
  auto b = f.takeKey(s2, "BIG");
  BOOST_REQUIRE_EQUAL(b.size(), 1u);
  BOOST_TEST((b[0].GetString() == value));
  // The stored value serves a later REGISTER and the ALL answer.
  auto late = f.connect("late");
  f.send(late, {f.reg("late", "BIG")});
  auto c = f.takeKey(late, "BIG");
  BOOST_REQUIRE_EQUAL(c.size(), 1u);
  BOOST_TEST((c[0].GetString() == value));
  f.send(late, {f.request("late", "ALL")});
  auto all = f.takeKey(late, "BIG");
  BOOST_REQUIRE_EQUAL(all.size(), 1u);
  BOOST_TEST((all[0].GetString() == value));
  // A second large write replaces it.
  const std::string second(DBCore::kShareValuesFrom * 2, 'z');
  f.send(pub, {f.notify("pub", "BIG", second, MOOS_BINARY_STRING)});
  auto d = f.takeKey(s1, "BIG");
  BOOST_REQUIRE_EQUAL(d.size(), 1u);
  BOOST_TEST((d[0].GetString() == second));
}
