// uLoadWatch (users guide ch. 51): thresholds per app and `any`, the forgiven first
// offenses (breach_trigger), near breaches, the statistics, and the app through
// InProcessComms with Listing 51.73's block and the Berta mission's.
#include <boost/test/unit_test.hpp>

#include "AppUnitTest.h"
#include "InProcessComms.h"
#include "LoadWatch.h"
#include "MissionFile.h"
#include "ULoadWatch.h"

using moos::test::contains;

namespace {
LoadWatch watch(const std::vector<std::string>& threshes, unsigned trigger = 1) {
  LoadWatch w;
  std::string why;
  for (const std::string& t : threshes) BOOST_REQUIRE_MESSAGE(w.addThresh(t, why), why);
  w.setBreachTrigger(trigger);
  return w;
}
}  // namespace

BOOST_AUTO_TEST_CASE(thresholds_by_app_in_any_case_with_any_as_fallback) {
  LoadWatch w = watch({"app=pHelmIvP, gapthresh=1.5", "app=any,           gapthresh=2.0"});
  BOOST_TEST(*w.threshold("PHELMIVP") == 1.5);
  BOOST_TEST(*w.threshold("USIMMARINE") == 2.0);
  LoadWatch none;
  BOOST_TEST(!none.threshold("PHELMIVP"));
  std::string why;
  BOOST_TEST(!none.addThresh("app=pHelmIvP", why));
  BOOST_TEST(!none.addThresh("app=x, gapthresh=-1", why));
  BOOST_TEST(!none.addThresh("name=x, gapthresh=2", why));
}

// breach_trigger = 1 (the default): the first offense is forgiven.
BOOST_AUTO_TEST_CASE(the_first_offenses_are_forgiven_then_each_is_a_breach) {
  LoadWatch w = watch({"app=pHelmIvP, gapthresh=1.5"});
  BOOST_TEST(!w.onGap("PHELMIVP", 4.0));  // start-up work: forgiven
  BOOST_TEST(!w.onGap("PHELMIVP", 1.2));
  auto e = w.onGap("PHELMIVP", 3.21);
  BOOST_REQUIRE(e);
  BOOST_TEST(!e->near);
  BOOST_TEST(e->text() == "PHELMIVP ITER_GAP 3.21 over thresh 1.5");
  BOOST_TEST(w.onGap("PHELMIVP", 1.6).has_value());
  BOOST_TEST(!w.onGap("USIMMARINE", 9.0));  // no threshold for it
  BOOST_TEST(w.breachCount() == 2u);
  BOOST_TEST(w.breachList() == "PHELMIVP");

  LoadWatch five = watch({"app=any, gapthresh=2.0"}, 5);  // the Berta missions' setting
  for (int i = 0; i < 5; ++i) BOOST_TEST(!five.onGap("PHOSTINFO", 3.0));
  BOOST_TEST(five.onGap("PHOSTINFO", 3.0).has_value());
}

// The guide's example: thresh 2.0, near_breach_thresh 0.6 -> a near breach from 1.6.
BOOST_AUTO_TEST_CASE(near_breaches_lie_the_fraction_of_the_way_to_the_threshold) {
  LoadWatch w = watch({"app=any, gapthresh=2.0"});
  w.setNearBreachThresh(0.6);
  BOOST_TEST(!w.onGap("PFOOBAR", 1.55));
  auto e = w.onGap("PFOOBAR", 1.7);
  BOOST_REQUIRE(e);
  BOOST_TEST(e->near);
  BOOST_TEST(e->text() == "PFOOBAR ITER_GAP 1.7 near thresh 2");
  BOOST_TEST(!w.onGap("PFOOBAR", 2.5));  // an offense (forgiven), not a near breach
  w.onGap("PBAR", 1.9);
  BOOST_TEST(w.nearBreachCount() == 2u);
  BOOST_TEST(w.nearBreachList() == "PFOOBAR,PBAR");
  BOOST_TEST(w.breachCount() == 0u);
}

BOOST_AUTO_TEST_CASE(statistics_average_and_maximum_per_app) {
  LoadWatch w;
  w.onGap("PHELMIVP", 1.0);
  w.onGap("PHELMIVP", 1.04);
  w.onLen("PHELMIVP", 0.01);
  w.onLen("PHELMIVP", 0.03);
  const LoadStats& s = w.stats().at("PHELMIVP");
  BOOST_TEST(s.avgGap() == 1.02, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(s.gap_max == 1.04);
  BOOST_TEST(s.avgLen() == 0.02, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(s.len_max == 0.03);
}

// Listing 51.73's block under the name uLoadWatch: thresholds, posts, appcast.
BOOST_AUTO_TEST_CASE(app_posts_warnings_and_the_listing_75_table) {
  const std::string block =
      "  AppTick = 4\n  CommsTick = 4\n  thresh = app=pHelmIvP, gapthresh=1.5\n"
      "  thresh = app=any,           gapthresh=2.0\n  near_breach_thresh = 0.9 // default is off\n"
      "  breach_trigger = 1      // default is 1\n";
  ULoadWatch app;
  InProcessComms comms("uLoadWatch", "henry");
  BOOST_REQUIRE(app.StartUp(
      "uLoadWatch",
      MissionFile::fromString(moos::test::blockMission("uLoadWatch", block), "l.moos"), comms));
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 0u, moos::test::appcastText(app));
  comms.Connect();
  BOOST_TEST(comms.Subscriptions().wildcards().count({"*_ITER_GAP", "*"}) == 1u);
  app.Step();
  BOOST_TEST(comms.PostedTo("ULW_BREACH_COUNT").at(0).GetDouble() == 0.0);
  BOOST_TEST(comms.PostedTo("ULW_NEAR_BREACH_COUNT").at(0).GetDouble() == 0.0);
  for (double gap : {5.0, 1.01, 3.0}) comms.Deliver("PHELMIVP_ITER_GAP", gap, "pHelmIvP");
  comms.Deliver("PHELMIVP_ITER_LEN", 0.01, "pHelmIvP");
  comms.Deliver("USIMMARINE_ITER_GAP", 1.95, "uSimMarine");
  app.Step();
  BOOST_TEST(comms.PostedTo("LOAD_WARNING").at(0).GetString() ==
             "PHELMIVP ITER_GAP 3 over thresh 1.5");
  BOOST_TEST(comms.PostedTo("ULW_BREACH").at(0).GetString() == "true");
  BOOST_TEST(comms.PostedTo("ULW_BREACH_COUNT").back().GetDouble() == 1.0);
  BOOST_TEST(comms.PostedTo("ULW_BREACH_LIST").back().GetString() == "PHELMIVP");
  BOOST_TEST(comms.PostedTo("ULW_NEAR_BREACH_LIST").back().GetString() == "USIMMARINE");
  BOOST_TEST(app.GetAppCast().getRunWarningCount() == 1u);
  const std::string text = moos::test::appcastText(app);
  BOOST_TEST(contains(text, "Configured Thresholds:\nANY: 2\nPHELMIVP: 1.5\n"), text);
  BOOST_TEST(contains(text, "Application  AvgGap  MaxGap  AvgLen  MaxLen\n"), text);
  BOOST_TEST(contains(text, "PHELMIVP     3.00    5.00    0.01    0.01\n"), text);
  BOOST_TEST(contains(text, "USIMMARINE   1.95    1.95    0.00    0.00\n"), text);
}

BOOST_AUTO_TEST_CASE(bad_lines_are_named) {
  ULoadWatch app;
  InProcessComms comms("uLoadWatch", "henry");
  BOOST_REQUIRE(
      app.StartUp("uLoadWatch",
                  MissionFile::fromString(moos::test::blockMission("uLoadWatch",
                                                                   "  thresh = app=pHelmIvP\n"
                                                                   "  near_breach_thresh = 1.5\n"
                                                                   "  breach_trigger = -2\n"),
                                          "b.moos"),
                  comms));
  const std::string text = moos::test::appcastText(app);
  BOOST_TEST(app.GetAppCast().getConfigWarningCount() == 4u, text);  // and no thresh at all
  BOOST_TEST(contains(text, "expected thresh = app=NAME, gapthresh=N"), text);
}
