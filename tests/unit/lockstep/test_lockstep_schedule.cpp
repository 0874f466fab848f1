// The lock-step clock's rounds: who is due when, joins and leaves at round boundaries in name
// order, the status rounds, periods on a common grid, halting.
#include <boost/test/unit_test.hpp>

#include "LockStepSchedule.h"

namespace {

constexpr int64_t kMs = 1'000'000;
constexpr int64_t kS = 1'000'000'000;

std::vector<std::string> names(const std::vector<LockStepSchedule::Member>& members) {
  std::vector<std::string> out;
  for (const auto& m : members) out.push_back(m.name);
  return out;
}

// Answers every tick of each round until the clock passes `until`; the rounds' (t, due).
std::vector<std::pair<int64_t, std::vector<LockStepSchedule::Id>>> runUntil(LockStepSchedule& s,
                                                                            int64_t until) {
  std::vector<std::pair<int64_t, std::vector<LockStepSchedule::Id>>> out;
  while (true) {
    auto r = s.next();
    BOOST_REQUIRE(r);
    if (r->idle || r->t > until) break;
    if (!r->due.empty()) out.emplace_back(r->t, r->due);
    for (auto id : r->due) s.done(id);
  }
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_clock_starts_when_every_awaited_name_has_arrived) {
  LockStepSchedule s({"pHelmIvP", "pLogger", "pHelmIvP"}, 2 * kS);
  BOOST_TEST(!s.started());
  BOOST_TEST(s.missing() == (std::vector<std::string>{"pHelmIvP", "pLogger"}));
  s.arrived("pLogger");
  s.arrived("uXMS");  // not awaited: changes nothing
  BOOST_TEST(s.missing() == std::vector<std::string>{"pHelmIvP"});
  BOOST_TEST(!s.next());  // no rounds before the start
  s.arrived("pHelmIvP");
  BOOST_TEST(s.missing().empty());
}

BOOST_AUTO_TEST_CASE(first_round_grants_every_initial_participant_in_name_order) {
  LockStepSchedule s({}, 2 * kS);
  s.join(3, "pLogger", 125 * kMs);
  s.join(1, "uSimMarine", 100 * kMs);
  s.join(2, "pHelmIvP", 250 * kMs);
  s.start();
  auto r = s.next();
  BOOST_REQUIRE(r);
  BOOST_TEST(r->t == 0);
  BOOST_TEST(names(r->joined) == (std::vector<std::string>{"pHelmIvP", "pLogger", "uSimMarine"}));
  BOOST_TEST(r->due == (std::vector<LockStepSchedule::Id>{2, 3, 1}));
  BOOST_TEST(s.roundInProgress());
  BOOST_TEST(!s.next());  // nothing moves until every tick is answered
  BOOST_TEST(s.waitingFor() == (std::vector<std::string>{"pHelmIvP", "pLogger", "uSimMarine"}));
  s.done(2);
  s.done(3);
  BOOST_TEST(s.waitingFor() == std::vector<std::string>{"uSimMarine"});
  s.done(3);  // a second answer counts once
  BOOST_TEST(s.roundInProgress());
  s.done(1);
  BOOST_TEST(!s.roundInProgress());
}

BOOST_AUTO_TEST_CASE(rounds_jump_to_the_next_due_time_and_periods_share_one_grid) {
  LockStepSchedule s({}, 100 * kS);
  s.join(1, "a", 100 * kMs);
  s.join(2, "b", 250 * kMs);
  s.start();
  auto rounds = runUntil(s, 500 * kMs);
  std::vector<int64_t> times;
  for (auto& [t, due] : rounds) times.push_back(t);
  BOOST_TEST(times == (std::vector<int64_t>{0, 100 * kMs, 200 * kMs, 250 * kMs, 300 * kMs,
                                            400 * kMs, 500 * kMs}));
  // Both at 0 and 500 ms: one round each, not two.
  BOOST_TEST(rounds.front().second.size() == 2u);
  BOOST_TEST(rounds.back().second.size() == 2u);
  BOOST_TEST(rounds[3].second == std::vector<LockStepSchedule::Id>{2});
}

BOOST_AUTO_TEST_CASE(status_rounds_come_every_period_before_the_ticks_of_that_time) {
  LockStepSchedule s({}, 2 * kS);
  s.join(1, "a", 1500 * kMs);
  s.start();
  std::vector<std::pair<int64_t, bool>> seen;
  while (true) {
    auto r = s.next();
    BOOST_REQUIRE(r);
    if (r->t > 6 * kS) break;
    seen.emplace_back(r->t, r->status);
    for (auto id : r->due) s.done(id);
  }
  using P = std::pair<int64_t, bool>;
  BOOST_TEST(
      (seen == std::vector<P>{P{0, false}, P{1500 * kMs, false}, P{2 * kS, true}, P{3 * kS, false},
                              P{4 * kS, true}, P{4500 * kMs, false}, P{6 * kS, true}}));
}

BOOST_AUTO_TEST_CASE(a_late_joiner_enters_at_the_next_boundary_on_its_own_grid) {
  LockStepSchedule s({}, 100 * kS);
  s.join(1, "a", 100 * kMs);
  s.start();
  s.next();  // t = 0
  s.done(1);
  auto r = s.next();
  BOOST_REQUIRE(r);
  BOOST_TEST(r->t == 100 * kMs);
  s.join(2, "late", 250 * kMs);  // during the round at 100 ms
  BOOST_TEST(!s.isScheduled(2));
  BOOST_TEST(s.isParticipant(2));
  s.done(1);
  r = s.next();
  BOOST_REQUIRE(r);
  BOOST_TEST(names(r->joined) == std::vector<std::string>{"late"});
  BOOST_TEST(r->t == 200 * kMs);
  BOOST_TEST(r->due == std::vector<LockStepSchedule::Id>{1});
  s.done(1);
  r = s.next();
  BOOST_TEST(r->t == 250 * kMs);  // the first multiple of its period after 100 ms
  BOOST_TEST(r->due == std::vector<LockStepSchedule::Id>{2});
  BOOST_TEST(s.scheduledNewestFirst() == (std::vector<LockStepSchedule::Id>{2, 1}));
}

BOOST_AUTO_TEST_CASE(leaving_takes_effect_at_the_boundary_and_halt_stops_the_clock) {
  LockStepSchedule s({}, 100 * kS);
  s.join(1, "b", 100 * kMs);
  s.join(2, "a", 100 * kMs);
  s.join(3, "c", 100 * kMs);
  s.start();
  auto r = s.next();
  s.leave(3, false);
  s.leave(1, true);
  BOOST_TEST(!s.remove(1));  // its connection closing first does not announce it early
  s.done(2);
  s.done(3);
  r = s.next();
  BOOST_REQUIRE(r);
  BOOST_TEST(names(r->left) == (std::vector<std::string>{"b", "c"}));
  BOOST_TEST(r->idle);
  BOOST_TEST(s.halted());
  BOOST_TEST(r->due.empty());
  r = s.next();
  BOOST_TEST(r->idle);
  BOOST_TEST(r->left.empty());
}

BOOST_AUTO_TEST_CASE(a_participant_that_disconnects_counts_as_done) {
  LockStepSchedule s({}, 100 * kS);
  s.join(1, "a", 100 * kMs);
  s.join(2, "b", 100 * kMs);
  s.start();
  s.next();
  s.done(1);
  BOOST_TEST(s.remove(2));
  BOOST_TEST(!s.roundInProgress());
  BOOST_TEST(!s.remove(2));
  auto r = s.next();
  BOOST_TEST(r->due == std::vector<LockStepSchedule::Id>{1});
}

BOOST_AUTO_TEST_CASE(nobody_scheduled_leaves_the_clock_idle_until_someone_joins) {
  LockStepSchedule s({}, 2 * kS);
  s.start();
  auto r = s.next();
  BOOST_REQUIRE(r);
  BOOST_TEST(r->idle);
  s.join(7, "x", 200 * kMs);
  r = s.next();
  BOOST_TEST(!r->idle);
  BOOST_TEST(r->t == 0);  // the clock never ran: its first round is at the start
  BOOST_TEST(r->due == std::vector<LockStepSchedule::Id>{7});
}

BOOST_AUTO_TEST_CASE(a_new_period_moves_the_next_tick_onto_its_grid) {
  LockStepSchedule s({}, 100 * kS);
  s.join(1, "a", 100 * kMs);
  s.start();
  s.next();  // t = 0
  s.setPeriod(1, 300 * kMs);
  s.done(1);
  auto r = s.next();
  BOOST_TEST(r->t == 300 * kMs);
}
