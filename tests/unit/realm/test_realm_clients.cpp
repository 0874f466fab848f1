#include <boost/test/unit_test.hpp>

#include "RealmClients.h"

namespace {
RealmCastRequest req(const std::string& text) { return *RealmCastRequest::parse(text); }
}  // namespace

BOOST_AUTO_TEST_CASE(a_five_second_request_gets_six_realmcasts_at_0_8) {
  RealmClients c;
  BOOST_TEST(c.add(req("client=pmv,duration=5,proc=pHelmIvP"), 100));
  unsigned casts = 0;
  for (double t = 100; t < 110; t += 0.05) casts += c.dueRealmCasts(t, 0.8).size();
  BOOST_TEST(casts == 6u);  // guide 68.4.3
}

BOOST_AUTO_TEST_CASE(the_first_realmcast_goes_out_at_once_and_requests_renew) {
  RealmClients c;
  c.add(req("client=pmv,duration=2,proc=pHelmIvP"), 0);
  BOOST_TEST(c.dueRealmCasts(0.01, 0.8).size() == 1u);
  BOOST_TEST(c.dueRealmCasts(0.5, 0.8).empty());
  // The same content again only extends the request: no new pipe, no extra cast.
  BOOST_TEST(!c.add(req("client=pmv,duration=2,proc=pHelmIvP"), 0.6));
  BOOST_TEST(c.dueRealmCasts(0.7, 0.8).empty());
  BOOST_TEST(c.dueRealmCasts(0.82, 0.8).size() == 1u);
  // New content: a new pipe, served at once.
  BOOST_TEST(c.add(req("client=pmv,duration=2,nosrc,proc=pNodeReporter"), 0.9));
  auto due = c.dueRealmCasts(0.9, 0.8);
  BOOST_REQUIRE(due.size() == 1u);
  BOOST_TEST(due[0].proc == "pNodeReporter");
  BOOST_TEST(!due[0].format.show_source);
  BOOST_TEST(c.dueRealmCasts(10, 0.8).empty());  // expired
  BOOST_TEST(c.active(10).empty());
}

BOOST_AUTO_TEST_CASE(watched_variables_are_cast_when_written_at_most_once_an_interval) {
  RealmClients c;
  c.add(req("client=pmv,duration=5,vars=DEPLOY:RETURN"), 0);
  auto first = c.dueWatchCasts(0.1, 0.8);
  BOOST_REQUIRE(first.size() == 2u);  // both at once
  BOOST_TEST(first[0].var == "DEPLOY");
  BOOST_TEST(first[0].client == "pmv");
  BOOST_TEST(first[0].content == "vars=DEPLOY,RETURN");
  BOOST_TEST(c.dueWatchCasts(0.2, 0.8).empty());  // nothing new
  c.noteMail("DEPLOY");
  c.noteMail("NAV_X");                            // not watched
  BOOST_TEST(c.dueWatchCasts(0.5, 0.8).empty());  // too soon
  auto later = c.dueWatchCasts(0.95, 0.8);
  BOOST_REQUIRE(later.size() == 1u);
  BOOST_TEST(later[0].var == "DEPLOY");
  c.noteMail("DEPLOY");
  BOOST_TEST(c.dueWatchCasts(6, 0.8).empty());  // the request ran out
}

BOOST_AUTO_TEST_CASE(recent_runs_group_successive_casts_and_keep_five) {
  RealmClients c;
  c.noteCast("pmv", "pHelmIvP", false, 1);
  c.noteCast("pmv", "pHelmIvP", false, 2);
  c.noteCast("pmv", "vars=DEPLOY", true, 3);
  for (int i = 0; i < 4; ++i) c.noteCast("pmv", "app" + std::to_string(i), false, 4 + i);
  BOOST_TEST(c.realmCastCount() == 6u);
  BOOST_TEST(c.watchCastCount() == 1u);
  BOOST_REQUIRE(c.recentRuns().size() == 5u);
  BOOST_TEST(c.recentRuns().front().content == "app3");
  BOOST_TEST(c.recentRuns().back().content == "vars=DEPLOY");
  c.noteCast("pmv", "app3", false, 9);
  BOOST_TEST(c.recentRuns().front().count == 2u);
  BOOST_TEST(c.recentRuns().front().time == 9.0);
}
