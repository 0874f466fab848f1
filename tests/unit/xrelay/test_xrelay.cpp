// pXRelay (users guide 4.8): one post per iteration after mail, counting 1, 2, 3...; the
// rates it reports; and the app through InProcessComms with the xrelay.moos blocks.
#include <boost/test/unit_test.hpp>

#include "InProcessComms.h"
#include "MissionFile.h"
#include "PXRelay.h"
#include "RateMeter.h"
#include "Relay.h"

BOOST_AUTO_TEST_CASE(relay_posts_once_per_iteration_after_mail) {
  Relay r;
  BOOST_TEST(!r.iterate());
  r.onIncoming();
  r.onIncoming();  // two mails before one iteration: one post
  BOOST_TEST(*r.iterate() == 1.0);
  BOOST_TEST(!r.iterate());
  r.onIncoming();
  BOOST_TEST(*r.iterate() == 2.0);
  BOOST_TEST(r.posts() == 2u);
}

BOOST_AUTO_TEST_CASE(rate_meter_counts_events_per_second_in_its_window) {
  RateMeter m(5);
  BOOST_TEST(m.rate(0) == 0.0);
  for (int i = 0; i <= 100; ++i) m.event(i * 0.04);                      // 25 Hz for 4 s
  BOOST_TEST(m.rate(4.0) == 25.25, boost::test_tools::tolerance(1e-9));  // 101 events in 4 s
  for (int i = 101; i <= 250; ++i) m.event(i * 0.04);  // to 10 s: the window is full
  BOOST_TEST(m.rate(10.0) == 25.0, boost::test_tools::tolerance(0.01));
  BOOST_TEST(m.rate(20.0) == 0.0);  // quiet for longer than the window
}

// Listing 4.5's pXRelay_PEARS block under its alias: APPLES mail makes PEARS posts.
BOOST_AUTO_TEST_CASE(app_under_its_alias_relays_apples_into_pears) {
  const char* mission =
      "ProcessConfig = pXRelay_PEARS\n{\n  AppTick = 25\n  CommsTick = 25\n"
      "  INCOMING_VAR  = APPLES\n  OUTGOING_VAR = PEARS\n}\n";
  PXRelay app;
  InProcessComms comms("pXRelay_PEARS", "xrelay");
  BOOST_REQUIRE(app.StartUp("pXRelay_PEARS", MissionFile::fromString(mission, "x.moos"), comms));
  comms.Connect();
  BOOST_TEST(comms.Subscriptions().has("APPLES"));
  app.Step();
  BOOST_TEST(comms.PostedTo("PEARS").empty());
  BOOST_TEST(comms.PostedTo("PEARS_ITER_HZ").size() == 1u);
  comms.Deliver("APPLES", 1.0);
  app.Step();
  comms.Deliver("APPLES", 1.0);
  app.Step();
  BOOST_REQUIRE_EQUAL(comms.PostedTo("PEARS").size(), 2u);
  BOOST_TEST(comms.PostedTo("PEARS")[1].GetDouble() == 2.0);
  BOOST_TEST(comms.PostedTo("PEARS_POST_HZ").size() == 3u);
}

BOOST_AUTO_TEST_CASE(app_without_its_variables_does_not_start) {
  PXRelay app;
  InProcessComms comms("pXRelay", "xrelay");
  BOOST_TEST(!app.StartUp("pXRelay",
                          MissionFile::fromString("ProcessConfig = pXRelay\n{\n"
                                                  "  OUTGOING_VAR = PEARS\n}\n",
                                                  "x.moos"),
                          comms));
}
