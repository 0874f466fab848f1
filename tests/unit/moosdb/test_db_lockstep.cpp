// DBCore as the lock-step clock (docs/lockstep.md), without sockets: the start waits for the
// awaited names, rounds of ticks, posts held to the end of their round and applied in
// sender-name order, passive clients, the DB's reports on the lock-step clock, halting.
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "DBCore.h"
#include "DecodedMail.h"
#include "LockStepProtocol.h"

using namespace moos::db;

namespace {

constexpr double kStart = 5000;

struct Fixture {
  std::vector<std::string> logs;
  std::unique_ptr<DBCore> db;

  explicit Fixture(std::vector<std::string> wait_for = {}) {
    DBCoreOptions o;
    o.community = "ls";
    o.hostname = "box";
    LockStepSettings s;
    s.start = kStart;
    s.wait_for = std::move(wait_for);
    o.lockstep = s;
    o.log = [this](const std::string& l) { logs.push_back(l); };
    db = std::make_unique<DBCore>(std::move(o));
  }

  ClientId connect(const std::string& name) {
    CMOOSMsg hello(MOOS_DATA, "asynchronous", name, 17.0);
    auto a = db->admit({hello});
    BOOST_REQUIRE_MESSAGE(a.id != 0, a.refusal);
    auto welcome = take(a.id);
    BOOST_REQUIRE(!welcome.empty());
    BOOST_TEST(welcome.front().GetSourceAux() == "hostname=box,lockstep=true");
    BOOST_TEST(welcome.front().GetTime() == db->now());
    return a.id;
  }
  // Connects and sends the first packet: with a join (a participant) or without (passive).
  ClientId participant(const std::string& name, double period, std::vector<CMOOSMsg> more = {}) {
    ClientId id = connect(name);
    std::vector<CMOOSMsg> first{CMOOSMsg(MOOS_NOTIFY, lockstep::kJoinVar, period, 0.0)};
    for (auto& m : more) first.push_back(m);
    send(id, first);
    return id;
  }
  ClientId passive(const std::string& name, std::vector<CMOOSMsg> first) {
    ClientId id = connect(name);
    send(id, std::move(first));
    return id;
  }

  std::vector<CMOOSMsg> take(ClientId id) { return takeMail(*db, id); }
  // "KEY=value" for each message owed, ticks as "TICK@<ms after the start>", joined by " ".
  std::string takeText(ClientId id) {
    std::string out;
    for (const CMOOSMsg& m : take(id)) {
      if (!out.empty()) out += " ";
      if (m.GetKey() == lockstep::kTickVar)
        out += "TICK@" + std::to_string(std::lround((m.GetDouble() - kStart) * 1000));
      else
        out += m.GetKey() + "=" + m.GetAsString();
    }
    return out;
  }
  void send(ClientId id, std::vector<CMOOSMsg> msgs) { db->handlePacket(id, msgs, 0.0); }
  void done(ClientId id, const std::string& extra = "") {
    send(id, {CMOOSMsg(MOOS_NOTIFY, lockstep::kDoneVar, "period=0" + extra, 0.0)});
  }
  static CMOOSMsg post(const std::string& key, const std::string& v, double t = 1.0) {
    return CMOOSMsg(MOOS_NOTIFY, key, v, t);
  }
  static CMOOSMsg reg(const std::string& key) { return CMOOSMsg(MOOS_REGISTER, key, 0.0, 0.0); }
};

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_clock_waits_for_the_awaited_names_and_announces_them_in_name_order) {
  Fixture f({"pLogger", "pHelmIvP", "iOriginal"});
  auto logger = f.participant("pLogger", 0.125, {Fixture::reg("DB_EVENT")});
  BOOST_TEST(f.takeText(logger) == "");  // nothing moves yet
  auto helm = f.participant("pHelmIvP", 0.25);
  BOOST_TEST(f.takeText(logger) == "");
  // A client whose first packet has no join is passive; it counts as arrived.
  auto original = f.passive("iOriginal", {Fixture::reg("X")});
  BOOST_TEST(f.db->now() == kStart);
  BOOST_TEST(
      (f.takeText(logger) == "DB_EVENT=connected=pHelmIvP DB_EVENT=connected=pLogger TICK@0"));
  BOOST_TEST(f.takeText(helm) == "TICK@0");
  BOOST_TEST(f.takeText(original) == "");
  BOOST_TEST(contains(f.logs, "lock-step: the clock starts at 5000.000"));
}

BOOST_AUTO_TEST_CASE(rounds_follow_the_periods_and_wait_for_every_answer) {
  Fixture f({"a", "b"});
  auto a = f.participant("a", 0.1);
  auto b = f.participant("b", 0.25);
  BOOST_TEST(f.takeText(a) == "TICK@0");
  BOOST_TEST(f.takeText(b) == "TICK@0");
  f.done(a);
  BOOST_TEST(f.takeText(a) == "");  // b has not answered: the clock stands at 0
  f.done(b);
  BOOST_TEST(f.takeText(a) == "TICK@100");
  BOOST_TEST(f.db->now() == kStart + 0.1);
  f.done(a);
  BOOST_TEST(f.takeText(a) == "TICK@200");
  f.done(a);
  BOOST_TEST(f.takeText(b) == "TICK@250");
  BOOST_TEST(f.takeText(a) == "");
  f.done(b);
  BOOST_TEST(f.takeText(a) == "TICK@300");
}

BOOST_AUTO_TEST_CASE(posts_of_a_round_reach_subscribers_after_it_in_sender_name_order) {
  Fixture f({"reader", "zed", "amy"});
  auto reader = f.participant("reader", 1.0, {Fixture::reg("V")});
  auto zed = f.participant("zed", 1.0);
  auto amy = f.participant("amy", 1.0);
  for (auto id : {reader, zed, amy}) {
    f.take(id);
    f.done(id);
  }
  f.take(reader);  // the round at 1 s
  // zed's posts arrive first, then amy's; every post of the round is held until it ends.
  f.send(zed, {Fixture::post("V", "z1", kStart + 1), Fixture::post("V", "z2", kStart + 1)});
  f.send(amy, {Fixture::post("V", "a1", kStart + 1)});
  f.done(zed);
  f.done(amy);
  BOOST_TEST(f.takeText(reader) == "");
  f.done(reader);
  BOOST_TEST((f.takeText(reader) == "V=a1 V=z1 V=z2 TICK@2000"));
}

BOOST_AUTO_TEST_CASE(stamps_are_kept_in_a_tick_and_set_by_the_db_outside_one) {
  Fixture f({"reader", "app"});
  auto reader = f.participant("reader", 1.0, {Fixture::reg("V")});
  // Posted before its first tick (an app's OnStartUp): stamped with the DB's time.
  auto app = f.participant("app", 1.0, {Fixture::post("V", "early", 123.0)});
  auto first = f.take(reader);
  BOOST_REQUIRE(first.size() == 2u);
  BOOST_TEST(first[0].GetString() == "early");
  BOOST_TEST(first[0].GetTime() == kStart);
  f.take(app);
  f.send(app, {Fixture::post("V", "in_tick", kStart - 7)});  // its own stamp, kept
  f.done(app);
  f.done(reader);
  auto second = f.take(reader);
  BOOST_REQUIRE(second.size() == 2u);
  BOOST_TEST(second[0].GetTime() == kStart - 7);
}

BOOST_AUTO_TEST_CASE(passive_clients_are_served_at_once_and_stay_out_of_the_reports) {
  Fixture f;
  auto app = f.participant("app", 0.5, {Fixture::reg("POKE"), Fixture::reg("DB_CLIENTS")});
  f.take(app);
  auto poker = f.passive("uPokeDB", {Fixture::reg("POKE")});
  // A passive post is applied at once, mid-round, stamped with the DB's time.
  f.send(poker, {Fixture::post("POKE", "hi", 42.0)});
  auto seen = f.take(app);
  BOOST_REQUIRE(seen.size() == 1u);
  BOOST_TEST(seen[0].GetString() == "hi");
  BOOST_TEST(seen[0].GetTime() == kStart);
  // Participants' rounds go on; at 2 s the reports list the participant only.
  for (int i = 0; i < 3; ++i) {
    f.done(app);
    f.take(app);
  }
  f.done(app);
  auto report = f.takeText(app);
  BOOST_TEST((report == "DB_CLIENTS=app, TICK@2000"));
  f.db->disconnect(poker);  // a passive client leaves no DB_EVENT either
  BOOST_TEST(f.takeText(app) == "");
}

BOOST_AUTO_TEST_CASE(the_db_variables_follow_the_lock_step_clock) {
  Fixture f;
  auto app = f.participant(
      "app", 1.0, {Fixture::reg("DB_TIME"), Fixture::reg("DB_UPTIME"), Fixture::reg("DB_QOS")});
  f.take(app);  // the values of start-up, then the first tick
  f.done(app);
  f.take(app);
  f.done(app);
  std::vector<CMOOSMsg> at2 = f.take(app);
  BOOST_REQUIRE(at2.size() == 4u);
  BOOST_TEST(at2[0].GetKey() == "DB_TIME");
  BOOST_TEST(at2[0].GetDouble() == kStart + 2);
  BOOST_TEST(at2[1].GetDouble() == 2.0);                 // DB_UPTIME
  BOOST_TEST(at2[2].GetString() == "app=0:0:1e+09:0,");  // DB_QOS: nothing to measure
}

BOOST_AUTO_TEST_CASE(a_halting_leave_ends_the_run_at_the_round_boundary) {
  Fixture f({"logger", "finisher"});
  auto logger = f.participant("logger", 0.5, {Fixture::reg("DB_EVENT"), Fixture::reg("V")});
  auto finisher = f.participant("finisher", 0.5);
  auto poker_after = f.passive("poker", {Fixture::reg("V")});
  f.take(logger);
  f.take(finisher);
  f.done(finisher, ",leave,halt");
  f.db->disconnect(finisher);  // its connection may close before the round ends
  BOOST_TEST(f.takeText(logger) == "");
  f.done(logger);
  BOOST_TEST(f.takeText(logger) == "DB_EVENT=disconnected=finisher");
  BOOST_TEST(contains(f.logs,
                      "lock-step: the clock halted at 5000.000 (a client leaving said the "
                      "run is over)"));
  // No more ticks; what participants post now is dropped, passive posts still apply.
  f.send(logger, {Fixture::post("V", "late")});
  f.send(poker_after, {Fixture::post("V", "poke")});
  BOOST_TEST(f.takeText(logger) == "V=poke");
  f.db->disconnect(logger);
  BOOST_TEST(f.takeText(poker_after) == "V=poke");
}

BOOST_AUTO_TEST_CASE(a_participant_that_disconnects_mid_round_ends_its_part) {
  Fixture f({"a", "b"});
  auto a = f.participant("a", 1.0, {Fixture::reg("DB_EVENT")});
  auto b = f.participant("b", 1.0);
  f.take(a);
  f.take(b);
  f.done(a);
  f.db->disconnect(b);
  BOOST_TEST((f.takeText(a) == "DB_EVENT=disconnected=b TICK@1000"));
}

BOOST_AUTO_TEST_CASE(a_late_joiner_is_announced_at_the_next_boundary) {
  Fixture f;
  auto a = f.participant("a", 0.5, {Fixture::reg("DB_EVENT")});
  BOOST_TEST(f.takeText(a) == "DB_EVENT=connected=a TICK@0");  // it starts an empty community
  auto late = f.participant("late", 0.2);
  BOOST_TEST(f.takeText(late) == "");
  f.done(a);
  // It enters when the round at 0 is over, at the first multiple of its period after it.
  BOOST_TEST(f.takeText(a) == "DB_EVENT=connected=late");
  BOOST_TEST(f.takeText(late) == "TICK@200");
  f.done(late);
  BOOST_TEST(f.takeText(late) == "TICK@400");
  f.done(late);
  BOOST_TEST(f.takeText(a) == "TICK@500");
  BOOST_TEST(f.takeText(late) == "");
  f.done(a);
  BOOST_TEST(f.takeText(late) == "TICK@600");
}

BOOST_AUTO_TEST_CASE(the_start_time_out_starts_without_the_missing) {
  Fixture f({"a", "never"});
  auto a = f.participant("a", 1.0);
  f.db->lockStepPoll(100.0);
  f.db->lockStepPoll(102.5);
  BOOST_TEST(contains(f.logs, "lock-step: waiting for never before starting the clock"));
  BOOST_TEST(f.takeText(a) == "");
  f.db->lockStepPoll(110.0);
  BOOST_TEST(f.takeText(a) == "TICK@0");
  BOOST_TEST(f.logs.back() == "lock-step: the clock starts at 5000.000");
}
