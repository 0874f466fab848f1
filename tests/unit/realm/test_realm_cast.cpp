#include <boost/test/unit_test.hpp>

#include "RealmCast.h"
#include "WatchCast.h"

BOOST_AUTO_TEST_CASE(realmcast_serialises_as_the_guide_shows) {
  RealmCast c{"ben", "pProxonoi", 33, {"=====", "pProxonoi   ben (33)", "====="}};
  BOOST_TEST(c.serialize() ==
             "node=ben!Q!proc=pProxonoi!Q!count=33!Q!=====!Z!pProxonoi   ben (33)!Z!=====");
  BOOST_TEST((RealmCast::parse(c.serialize()) == c));
}

BOOST_AUTO_TEST_CASE(realmcast_lines_may_hold_the_field_separator) {
  RealmCast c{"abe", "pHelmIvP", 1, {"VAL  a!Q!b", ""}};
  auto back = RealmCast::parse(c.serialize());
  BOOST_REQUIRE(back);
  BOOST_TEST((*back == c));
}

BOOST_AUTO_TEST_CASE(malformed_realmcasts_are_refused) {
  BOOST_TEST(!RealmCast::parse("node=abe!Q!proc=x"));
  BOOST_TEST(!RealmCast::parse("proc=x!Q!node=abe!Q!count=1!Q!line"));
  BOOST_TEST(!RealmCast::parse("node=abe!Q!proc=x!Q!count=many!Q!line"));
}

BOOST_AUTO_TEST_CASE(watchcast_round_trips_with_separators_in_the_value) {
  WatchCast w{"abe", "DEPLOY", "uPokeDB", "shoreside", 1.7e9, "true!Q!really"};
  const std::string text = w.serialize();
  BOOST_TEST(text ==
             "node=abe!Q!var=DEPLOY!Q!src=uPokeDB!Q!comm=shoreside!Q!time=1700000000.00!Q!"
             "val=true!Q!really");
  BOOST_TEST((WatchCast::parse(text) == w));
  BOOST_TEST(!WatchCast::parse("node=abe!Q!var=DEPLOY"));
}
