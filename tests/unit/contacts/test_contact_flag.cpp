// Contact flags with trigger tags (guide 15.3.1) and range crossings (the m2_berta
// behavior file's "@<20 ROC=$[ROC]").
#include <boost/test/unit_test.hpp>

#include "ContactFlag.h"

BOOST_AUTO_TEST_CASE(tags_parse) {
  auto f = ContactFlag::parse("@cpa SEND_MESSAGE = true");
  BOOST_REQUIRE(f);
  BOOST_CHECK_EQUAL(f->tag, "cpa");
  BOOST_CHECK_EQUAL(f->flag.var, "SEND_MESSAGE");
  BOOST_CHECK_EQUAL(f->flag.value, "true");
  f = ContactFlag::parse("@<20 ROC=$[ROC]");
  BOOST_REQUIRE(f);
  BOOST_CHECK_EQUAL(f->tag, "<");
  BOOST_CHECK_EQUAL(f->range, 20);
  BOOST_CHECK(ContactFlag::parse("@os_crosses_cn_bow X=1"));
  BOOST_CHECK(!ContactFlag::parse("@nowhere X=1"));
  BOOST_CHECK(!ContactFlag::parse("cpa X=1"));
  BOOST_CHECK(!ContactFlag::parse("@cpa"));
}

BOOST_AUTO_TEST_CASE(range_crossings_fire_once_on_the_way_in_or_out) {
  const auto in = *ContactFlag::parse("@<20 X=1");
  const auto out = *ContactFlag::parse("@>39 Y=1");
  ContactRelation a, b;
  a.range = 25;
  b.range = 19;
  const EncounterEvents none;
  BOOST_CHECK(in.fires(a, b, none));
  BOOST_CHECK(!in.fires(b, a, none));
  BOOST_CHECK(!out.fires(a, b, none));
  a.range = 38;
  b.range = 40;
  BOOST_CHECK(out.fires(a, b, none));
  EncounterEvents cpa;
  cpa.cpa = true;
  BOOST_CHECK(ContactFlag::parse("@cpa Z=1")->fires(a, b, cpa));
  BOOST_CHECK(!ContactFlag::parse("@cpa Z=1")->fires(a, b, none));
}
