// The heartbeat condition of users guide 59.4-59.5 on a clock the test sets: when the
// deadflags are due under once, repeat and reset, active at start or not.
#include <boost/test/unit_test.hpp>

#include "DeadManTimer.h"

namespace {
DeadManTimer timer(double max, bool active, PostPolicy policy, double start = 100) {
  DeadManTimer t;
  t.configure(max, active, policy);
  t.start(start);
  return t;
}
}  // namespace

BOOST_AUTO_TEST_CASE(policies_parse_case_insensitively) {
  BOOST_TEST((parsePostPolicy(" Repeat ") == PostPolicy::Repeat));
  BOOST_TEST((parsePostPolicy("reset") == PostPolicy::Reset));
  BOOST_TEST(!parsePostPolicy("twice"));
  BOOST_TEST(postPolicyText(PostPolicy::Once) == "once");
}

// The default: active from start-up, 10 s, posted once and never again.
BOOST_AUTO_TEST_CASE(once_posts_a_single_time_whatever_comes_later) {
  DeadManTimer t = timer(10, true, PostPolicy::Once);
  BOOST_TEST(!t.check(109.9));
  BOOST_TEST(*t.remaining(105) == 5.0);
  BOOST_TEST(t.check(110));
  BOOST_TEST(*t.remaining(111) == 0.0);
  BOOST_TEST(!t.check(111));
  t.heartbeat(112);
  BOOST_TEST(!t.check(130));  // silent again, but "once" is for good
  BOOST_TEST(t.postings() == 1u);
  BOOST_TEST(t.heartbeats() == 1u);
}

BOOST_AUTO_TEST_CASE(heartbeats_keep_the_condition_from_failing) {
  DeadManTimer t = timer(10, true, PostPolicy::Once);
  for (double now = 105; now < 200; now += 5) {
    t.heartbeat(now);
    BOOST_TEST(!t.check(now + 4.9));
  }
  BOOST_TEST(t.postings() == 0u);
  BOOST_TEST(*t.elapsed(197) == 2.0);
}

// active_at_start = false: "N/A" until the first heartbeat, then the timer runs.
BOOST_AUTO_TEST_CASE(inactive_at_start_waits_for_the_first_heartbeat) {
  DeadManTimer t = timer(60, false, PostPolicy::Repeat);
  BOOST_TEST(!t.active());
  BOOST_TEST(!t.remaining(500));
  BOOST_TEST(!t.elapsed(500));
  BOOST_TEST(!t.check(1000));
  t.heartbeat(1000);
  BOOST_TEST(*t.remaining(1023.0875) == 36.9125, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(!t.check(1059));
  BOOST_TEST(t.check(1060));
}

// repeat: on every check until a heartbeat, then armed again for the next silence.
BOOST_AUTO_TEST_CASE(repeat_posts_each_check_until_a_heartbeat) {
  DeadManTimer t = timer(10, true, PostPolicy::Repeat);
  BOOST_TEST(t.check(110));
  BOOST_TEST(t.check(110.25));
  BOOST_TEST(t.check(110.5));
  t.heartbeat(111);
  BOOST_TEST(!t.check(115));
  BOOST_TEST(t.check(121));
  BOOST_TEST(t.postings() == 4u);
}

// reset: one posting per silence of max_noheart, the timer starting over after each.
BOOST_AUTO_TEST_CASE(reset_posts_once_per_timeout) {
  DeadManTimer t = timer(10, true, PostPolicy::Reset);
  BOOST_TEST(t.check(110));
  BOOST_TEST(!t.check(110.5));
  BOOST_TEST(*t.remaining(115) == 5.0);
  BOOST_TEST(!t.check(119.9));
  BOOST_TEST(t.check(120));
  t.heartbeat(125);
  BOOST_TEST(!t.check(134));
  BOOST_TEST(t.check(135));
  BOOST_TEST(t.postings() == 3u);
}
