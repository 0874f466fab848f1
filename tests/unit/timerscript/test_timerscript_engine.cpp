// The uTimerScript engine on a fake clock: the test passes MOOS times to update().
#include <boost/test/unit_test.hpp>

#include "TimerScript.h"

namespace {

TimerScriptConfig script(const std::vector<std::string>& events) {
  TimerScriptConfig config;
  std::string why;
  for (const std::string& line : events) {
    auto event = ScriptEvent::parse(line, why);
    BOOST_REQUIRE_MESSAGE(event, line + ": " + why);
    config.events.push_back(*event);
  }
  return config;
}

ScriptRandomVar randomVar(const std::string& line) {
  std::string why;
  auto var = ScriptRandomVar::parse(line, why);
  BOOST_REQUIRE_MESSAGE(var, why);
  return *var;
}

// Posts from updates at t = from, from+step, ... up to `to` (inclusive).
std::vector<std::pair<double, ScriptPost>> run(TimerScript& s, double from, double to,
                                               double step = 0.25) {
  std::vector<std::pair<double, ScriptPost>> out;
  for (double t = from; t <= to + 1e-9; t += step)
    for (ScriptPost& p : s.update(t)) out.emplace_back(t, p);
  return out;
}

std::vector<std::string> texts(const std::vector<std::pair<double, ScriptPost>>& posts) {
  std::vector<std::string> out;
  for (const auto& [t, p] : posts) out.push_back(p.quit ? "QUIT" : p.var + "=" + p.text);
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(events_post_in_time_order_at_their_times) {
  TimerScript s(script({"var=C, val=3, time=3", "var=A, val=1, time=1", "var=B, val=two, time=2",
                        "quit, time=4"}),
                1);
  const auto posts = run(s, 100, 106);
  BOOST_TEST(texts(posts) == (std::vector<std::string>{"A=1", "B=two", "C=3", "QUIT"}),
             boost::test_tools::per_element());
  BOOST_TEST(posts[0].first == 101.0);
  BOOST_TEST(posts[1].first == 102.0);
  BOOST_TEST(posts[2].first == 103.0);
  BOOST_TEST(posts[3].first == 104.0);
  BOOST_TEST(posts[0].second.number.value_or(-1) == 1.0);  // numeric value posts as a double
  BOOST_TEST(!posts[1].second.number);
  BOOST_TEST(s.finished());
}

BOOST_AUTO_TEST_CASE(quotes_force_strings_and_macros_type_by_result) {
  TimerScript s(script({"var=A, val=\"99\"", "var=B, val=$[COUNT]", "var=C, val=$[IDX]",
                        "var=D, val=\"n=$[TCOUNT]\""}),
                1);
  const auto posts = run(s, 0, 0);
  BOOST_REQUIRE(posts.size() == 4u);
  BOOST_TEST(!posts[0].second.number);
  BOOST_TEST(posts[0].second.text == "99");
  BOOST_TEST(posts[1].second.number.value_or(-1) == 1.0);  // solely a macro: a double
  BOOST_TEST(!posts[2].second.number);                      // IDX always a string
  BOOST_TEST(posts[2].second.text == "002");
  BOOST_TEST(posts[3].second.text == "n=3");
}

BOOST_AUTO_TEST_CASE(time_warp_and_delay_start_stretch_the_schedule) {
  // delay_start 10 at warp 0.5: an event at time 0 is seen 20 s after the start (L11746).
  auto config = script({"var=A, val=1, time=0", "var=B, val=2, time=2"});
  config.delay_start = TimeRange{10, 10};
  config.time_warp = TimeRange{0.5, 0.5};
  TimerScript s(config, 1);
  const auto posts = run(s, 0, 30);
  BOOST_REQUIRE(posts.size() == 2u);
  BOOST_TEST(posts[0].first == 20.0);
  BOOST_TEST(posts[1].first == 24.0);
}

BOOST_AUTO_TEST_CASE(pause_stops_the_clock_and_toggle_resumes) {
  TimerScript s(script({"var=A, val=1, time=2"}), 1);
  s.update(0);
  s.update(1);
  BOOST_TEST(s.handlePause("TRUE"));
  BOOST_TEST(run(s, 1.25, 10).empty());
  BOOST_TEST(s.elapsed() == 1.0);
  BOOST_TEST(s.handlePause("toggle"));
  BOOST_TEST(!s.paused());
  const auto posts = run(s, 10.25, 12);
  BOOST_REQUIRE(posts.size() == 1u);
  BOOST_TEST(posts[0].first == 11.0);
  BOOST_TEST(!s.handlePause("maybe"));
}

BOOST_AUTO_TEST_CASE(initially_paused_script_waits) {
  auto config = script({"var=A, val=1, time=0"});
  config.paused = true;
  TimerScript s(config, 1);
  BOOST_TEST(run(s, 0, 5).empty());
  s.handlePause("false");
  BOOST_TEST(s.update(5.25).size() == 1u);
}

BOOST_AUTO_TEST_CASE(forward_jumps_to_the_next_event_or_by_an_amount) {
  TimerScript s(script({"var=A, val=1, time=50", "var=B, val=2, time=100"}), 1);
  s.update(0);
  s.forward(0);  // to the next event
  auto posts = s.update(0.1);
  BOOST_REQUIRE(posts.size() == 1u);
  BOOST_TEST(posts[0].var == "A");
  s.forward(45);
  BOOST_TEST(s.update(0.2).empty());  // 95.1 + 0.1
  BOOST_TEST(s.update(5.1).size() == 1u);
}

BOOST_AUTO_TEST_CASE(reset_all_posted_repeats_up_to_reset_max) {
  auto config = script({"var=A, val=$[COUNT]-$[TCOUNT], time=1"});
  config.reset_time = TimerScriptConfig::ResetTime::AllPosted;
  config.reset_max = 2;
  TimerScript s(config, 1);
  const auto posts = run(s, 0, 10);
  BOOST_TEST(texts(posts) == (std::vector<std::string>{"A=0-0", "A=0-1", "A=0-2"}),
             boost::test_tools::per_element());
  BOOST_TEST(posts[1].first == 2.0);
  BOOST_TEST(posts[2].first == 3.0);
  BOOST_TEST(s.resets() == 2u);
  BOOST_TEST(!s.reset());  // reset_max holds for cued resets too
  BOOST_TEST(s.statusString().find("resets=2/2") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(reset_after_elapsed_time_drops_pending_events) {
  auto config = script({"var=A, val=1, time=1", "var=B, val=2, time=5"});
  config.reset_time = TimerScriptConfig::ResetTime::Elapsed;
  config.reset_after = 3;
  TimerScript s(config, 1);
  const auto posts = run(s, 0, 6.5);  // reset at 3 and 6: B at 5 never comes
  BOOST_TEST(texts(posts) == (std::vector<std::string>{"A=1", "A=1"}),
             boost::test_tools::per_element());
  BOOST_TEST(posts[1].first == 4.0);
}

BOOST_AUTO_TEST_CASE(cued_reset_uses_delay_reset) {
  auto config = script({"var=A, val=1, time=1"});
  config.delay_reset = TimeRange{5, 5};
  TimerScript s(config, 1);
  BOOST_TEST(run(s, 0, 2).size() == 1u);
  BOOST_TEST(s.reset());
  const auto posts = run(s, 2.25, 10);
  BOOST_REQUIRE(posts.size() == 1u);
  BOOST_TEST(posts[0].first == 8.0);  // 2 + delay 5 + time 1
  const auto events = s.takeEvents();
  BOOST_REQUIRE(events.size() == 2u);
  BOOST_TEST(events[0] == "Script Start. Warp=1, DelayStart=0.0, DelayReset=0.0");
  BOOST_TEST(events[1] == "Script Re-Start. Warp=1, DelayStart=0.0, DelayReset=5.0");
}

BOOST_AUTO_TEST_CASE(conditions_pause_and_upon_awake_restarts_with_delay_start) {
  auto config = script({"var=GPS, val=\"RCVD_$[COUNT]\", time=1"});
  config.reset_time = TimerScriptConfig::ResetTime::AllPosted;
  config.upon_awake = TimerScriptConfig::UponAwake::Restart;
  config.delay_start = TimeRange{3, 3};
  TimerScript s(config, 1);
  s.setConditionsOk(false);
  BOOST_TEST(run(s, 0, 5).empty());  // conditions unmet: clock held
  s.setConditionsOk(true);           // first time met: the start, not a wake
  auto posts = run(s, 5.25, 9.5);
  BOOST_REQUIRE(posts.size() == 1u);
  BOOST_TEST(posts[0].first == 9.0);  // 5 + delay 3 + time 1
  BOOST_TEST(posts[0].second.text == "RCVD_0");
  s.setConditionsOk(false);
  BOOST_TEST(run(s, 9.75, 20).empty());
  s.setConditionsOk(true);  // awake: restart with the start delay again
  posts = run(s, 20.25, 24.5);
  BOOST_REQUIRE(posts.size() == 1u);
  BOOST_TEST(posts[0].first == 24.0);  // 20 + delay 3 + time 1
  BOOST_TEST(s.resets() == 3u);        // after 9.0, the wake at 20.25, after 24.0
}

BOOST_AUTO_TEST_CASE(atomic_script_finishes_when_conditions_fail_midway) {
  auto config = script({"var=A, val=1, time=1", "var=B, val=2, time=2", "var=C, val=3, time=3"});
  config.script_atomic = true;
  TimerScript s(config, 1);
  s.setConditionsOk(true);
  BOOST_TEST(run(s, 0, 1).size() == 1u);
  s.setConditionsOk(false);
  BOOST_TEST(run(s, 1.25, 3).size() == 2u);  // B and C still come
  BOOST_TEST(!s.conditionsOk());

  auto plain = script({"var=A, val=1, time=1", "var=B, val=2, time=2"});
  TimerScript p(plain, 1);
  BOOST_TEST(run(p, 0, 1).size() == 1u);
  p.setConditionsOk(false);
  BOOST_TEST(run(p, 1.25, 3).empty());  // not atomic: held
}

BOOST_AUTO_TEST_CASE(random_times_are_reproducible_with_a_seed_and_shuffle_redraws) {
  auto config = script({"var=A, val=1, time=0:100", "var=B, val=1, time=0:100"});
  config.reset_time = TimerScriptConfig::ResetTime::AllPosted;
  auto times = [](TimerScriptConfig c, unsigned seed) {
    TimerScript s(c, seed);
    std::vector<double> t;
    for (const auto& [at, p] : run(s, 0, 300, 0.5)) t.push_back(at);
    return t;
  };
  const auto first = times(config, 42);
  BOOST_TEST(first == times(config, 42), boost::test_tools::per_element());
  BOOST_TEST(first != times(config, 43));
  BOOST_REQUIRE(first.size() >= 4u);
  for (double t : first) BOOST_TEST(t <= 300.0);

  // Without shuffle the second pass repeats the first pass's offsets.
  config.shuffle = false;
  const auto same = times(config, 5);
  BOOST_REQUIRE(same.size() >= 4u);
  BOOST_TEST(same[2] - same[1] == same[0] + 0.5, boost::test_tools::tolerance(0.51));
}

BOOST_AUTO_TEST_CASE(random_vars_redrawn_by_key) {
  const std::string event = "var=R, val=\"$[P],$[S],$[Q]\", time=0";
  auto config = script({event, event});
  config.rand_vars = {randomVar("varname=P, min=0, max=1000, key=at_post"),
                      randomVar("varname=S, min=0, max=1000, key=at_start"),
                      randomVar("varname=Q, min=0, max=1000, key=at_reset")};
  config.reset_time = TimerScriptConfig::ResetTime::AllPosted;
  config.reset_max = 1;
  TimerScript s(config, 9);
  std::vector<std::vector<std::string>> values;
  for (const auto& [t, p] : run(s, 0, 1))
    values.push_back(std::vector<std::string>{p.text.substr(0, p.text.find(',')),
                                              p.text.substr(p.text.find(',') + 1)});
  BOOST_REQUIRE(values.size() == 4u);
  BOOST_TEST(values[0][0] != values[1][0]);  // at_post: new each post
  const std::string sq0 = values[0][1], sq2 = values[2][1];
  BOOST_TEST(values[1][1] == sq0);           // S and Q stay within a pass
  BOOST_TEST(sq0.substr(0, sq0.find(',')) == sq2.substr(0, sq2.find(',')));  // S: at start only
  BOOST_TEST(sq0 != sq2);  // Q: redrawn at the reset
}

BOOST_AUTO_TEST_CASE(status_string_has_the_documented_fields) {
  auto config = script({"var=A, val=1, time=1", "var=B, val=1, time=9"});
  config.script_name = "RND_TEST";
  config.time_warp = TimeRange{3, 3};
  config.shuffle = false;
  config.upon_awake = TimerScriptConfig::UponAwake::Restart;
  config.reset_max = 5;
  TimerScript s(config, 1);
  BOOST_TEST(s.statusDue(0));
  s.update(0);
  s.statusPosted(0);
  BOOST_TEST(!s.statusDue(1));
  s.update(2.0 / 3);  // elapsed 2: A posted
  BOOST_TEST(s.statusDue(2.0 / 3));
  BOOST_TEST(s.statusString() ==
             "name=RND_TEST, elapsed_time=2.00, posted=1, pending=1, paused=false, "
             "conditions_ok=true, time_warp=3, start_delay=0, shuffle=false, "
             "upon_awake=restart, resets=0/5");
  s.statusPosted(1);
  BOOST_TEST(!s.statusDue(2.9));
  BOOST_TEST(s.statusDue(3.0));  // two seconds since the last
}

BOOST_AUTO_TEST_CASE(amt_repeats_an_event_with_fresh_values) {
  auto config = script({"var=REPORT, val=start, time=0",
                        "var=REPORT, val=\"accidents=$[RND_VAL], unique_id=$[TCOUNT]\", time=0, "
                        "amt=100",
                        "var=REPORT, val=end, time=0"});
  config.rand_vars = {randomVar("varname=RND_VAL, min=0, max=50, key=at_post")};
  TimerScript s(config, 3);
  const auto posts = texts(run(s, 0, 0));
  BOOST_REQUIRE(posts.size() == 102u);
  BOOST_TEST(posts.front() == "REPORT=start");
  BOOST_TEST(posts[1].find(", unique_id=1") != std::string::npos, posts[1]);
  BOOST_TEST(posts[100].find(", unique_id=100") != std::string::npos, posts[100]);
  BOOST_TEST(posts.back() == "REPORT=end");
  BOOST_TEST(posts[1] != posts[2]);
}
