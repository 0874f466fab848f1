#include <boost/test/unit_test.hpp>

#include "ChannelSummary.h"

BOOST_AUTO_TEST_CASE(value_is_the_originals_form) {
  // As in the original's m2_berta shoreside log.
  BOOST_TEST(
      channelsValue("shoreside", {"MOOSDB_shoreside", "pLogger", "pRealm", "uTimerScript"}) ==
      "node=shoreside#channels=MOOSDB_shoreside,pLogger,pRealm,uTimerScript,");
}

BOOST_AUTO_TEST_CASE(tools_that_come_and_go_are_no_channels) {
  for (const char* app : {"uPokeDB", "uQueryDB", "uXMS_871", "uMAC_4430", ""})
    BOOST_TEST(!isRealmChannel(app), app);
  for (const char* app : {"pHelmIvP", "uXMS", "uMAC_shore", "MOOSDB_alpha", "uXMS_"})
    BOOST_TEST(isRealmChannel(app), app);
}

BOOST_AUTO_TEST_CASE(posted_at_once_on_change_and_ever_more_rarely_unchanged) {
  ChannelSummaryTimer t(5);
  const std::string a = "node=abe#channels=MOOSDB_abe,", b = "node=abe#channels=MOOSDB_abe,x,";
  BOOST_TEST(t.due(a, 0.0));
  t.posted(a, 0.0);
  BOOST_TEST(!t.due(a, 4.9));
  BOOST_TEST(t.due(b, 0.2));  // a change goes out at once
  t.posted(b, 0.2);
  BOOST_TEST(!t.due(b, 5.1));
  BOOST_TEST(t.due(b, 5.2));  // unchanged: after the interval...
  t.posted(b, 5.2);
  BOOST_TEST(!t.due(b, 55.1));
  BOOST_TEST(t.due(b, 55.2));  // ...then ten times that...
  t.posted(b, 55.2);
  BOOST_TEST(!t.due(b, 555.1));
  BOOST_TEST(t.due(b, 555.2));  // ...then a hundred times
  t.posted(a, 556);
  BOOST_TEST(t.due(a, 561));  // a change starts over
  BOOST_TEST(t.count() == 5u);
}
