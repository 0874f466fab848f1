#include <boost/test/unit_test.hpp>

#include "RealmCastRequest.h"

BOOST_AUTO_TEST_CASE(a_channel_request_with_every_tag_spelling) {
  auto r = RealmCastRequest::parse("client=pmv,duration=5,nosrc,nocomm,proc=pProxonoi");
  BOOST_REQUIRE(r);
  BOOST_TEST(r->client == "pmv");
  BOOST_TEST(r->duration == 5.0);
  BOOST_TEST(r->proc == "pProxonoi");
  BOOST_TEST(!r->isWatch());
  BOOST_TEST(!r->format.show_source);
  BOOST_TEST(!r->format.show_community);
  BOOST_TEST(r->format.show_subscriptions);
  BOOST_TEST(r->content() == "pProxonoi");
  for (const char* tags : {"nocom,nosub", "nocomm,nosubs"}) {
    auto t = RealmCastRequest::parse(std::string("client=a,duration=1,proc=p,") + tags);
    BOOST_REQUIRE(t);
    BOOST_TEST(!t->format.show_community);
    BOOST_TEST(!t->format.show_subscriptions);
  }
  auto all = RealmCastRequest::parse("client=a,duration=1,mask,wrap,trunc,utc,proc=p");
  BOOST_REQUIRE(all);
  BOOST_TEST((all->format.mask && all->format.wrap && all->format.trunc && all->format.utc));
  BOOST_TEST(all->format.show_source);  // a tag that is absent is off
}

BOOST_AUTO_TEST_CASE(a_watch_request_names_variables) {
  auto r = RealmCastRequest::parse("client=pmv,duration=5,vars=DEPLOY:RETURN:STATION_KEEP");
  BOOST_REQUIRE(r);
  BOOST_TEST(r->isWatch());
  BOOST_TEST(r->vars == std::vector<std::string>({"DEPLOY", "RETURN", "STATION_KEEP"}),
             boost::test_tools::per_element());
  BOOST_TEST(r->content() == "vars=DEPLOY,RETURN,STATION_KEEP");
}

BOOST_AUTO_TEST_CASE(requests_without_client_duration_or_content_are_refused) {
  BOOST_TEST(!RealmCastRequest::parse("duration=5,proc=pHelmIvP"));
  BOOST_TEST(!RealmCastRequest::parse("client=pmv,proc=pHelmIvP"));
  BOOST_TEST(!RealmCastRequest::parse("client=pmv,duration=0,proc=pHelmIvP"));
  BOOST_TEST(!RealmCastRequest::parse("client=pmv,duration=abc,proc=pHelmIvP"));
  BOOST_TEST(!RealmCastRequest::parse("client=pmv,duration=5"));
}
