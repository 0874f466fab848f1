#include <boost/test/unit_test.hpp>

#include "AppCastRequest.h"

BOOST_AUTO_TEST_CASE(parses_the_documented_example) {
  auto r = AppCastRequest::parse(
      "node=henry,app=uProcessWatch,duration=3.0,key=pMarineViewer:shore,thresh=any");
  BOOST_REQUIRE(r);
  BOOST_CHECK_EQUAL(r->node, "henry");
  BOOST_CHECK_EQUAL(r->app, "uProcessWatch");
  BOOST_CHECK_EQUAL(r->duration, 3.0);
  BOOST_CHECK_EQUAL(r->key, "pMarineViewer:shore");
  BOOST_CHECK(!r->run_warning_only);
  BOOST_CHECK(r->matches("henry", "uProcessWatch"));
  BOOST_CHECK(r->matches("HENRY", "uprocesswatch"));
  BOOST_CHECK(!r->matches("gilda", "uProcessWatch"));
  BOOST_CHECK(!r->matches("henry", "pHelmIvP"));
}

BOOST_AUTO_TEST_CASE(all_any_threshold_and_limits) {
  auto r =
      AppCastRequest::parse("node=all,app=any,duration=100,key=uMAC_220:app,thresh=run_warning");
  BOOST_REQUIRE(r);
  BOOST_CHECK(r->matches("x", "y"));
  BOOST_CHECK(r->run_warning_only);
  BOOST_CHECK_EQUAL(r->duration, 30.0);
  BOOST_CHECK(!AppCastRequest::parse("app=x,duration=3"));  // no node
  BOOST_CHECK(!AppCastRequest::parse("node=a,app=x,duration=abc"));
  BOOST_CHECK(!AppCastRequest::parse("node=a,app=x,thresh=sometimes"));
  BOOST_CHECK(!AppCastRequest::parse(""));
  BOOST_CHECK(!AppCastRequest::parse(",,,==,"));
}

BOOST_AUTO_TEST_CASE(per_key_bookkeeping) {
  AppCastRequests reqs;
  BOOST_CHECK(!reqs.requested(0, 0));
  reqs.add(*AppCastRequest::parse("node=a,app=b,duration=3,key=k1,thresh=run_warning"), 100);
  BOOST_CHECK(!reqs.requested(101, 0));  // no run warning yet
  BOOST_CHECK(reqs.requested(101, 1));   // a new one
  reqs.published(1);
  BOOST_CHECK(!reqs.requested(101.5, 1));  // already seen
  BOOST_CHECK(reqs.requested(102, 2));
  BOOST_CHECK(!reqs.requested(104, 2));  // expired
  reqs.add(*AppCastRequest::parse("node=a,app=b,duration=3,key=k2,thresh=any"), 200);
  BOOST_CHECK(reqs.requested(202, 0));
  BOOST_CHECK_EQUAL(reqs.size(), 1u);  // the expired key was dropped
  reqs.add(*AppCastRequest::parse("node=a,app=b,duration=3,key=k2,thresh=any"), 202.5);
  BOOST_CHECK(reqs.requested(205, 0));  // refreshed
}
