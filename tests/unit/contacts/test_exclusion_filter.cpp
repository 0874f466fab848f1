// Contact exclusion filters (guide 15.2, 49.5): match and ignore lists, regions, and the
// strict_ignore table of 15.2.3.
#include <boost/test/unit_test.hpp>

#include "ExclusionFilter.h"

namespace {

ContactRecord contact(const std::string& name, const std::string& type, const std::string& group,
                      double x = 0, double y = 0) {
  ContactRecord c;
  c.name = name;
  c.type = type;
  c.group = group;
  c.x = x;
  c.y = y;
  return c;
}

}  // namespace

BOOST_AUTO_TEST_CASE(an_empty_filter_passes_everything) {
  ExclusionFilter f;
  BOOST_CHECK(f.empty());
  BOOST_CHECK(f.passes(contact("abe", "", "")));
  BOOST_CHECK_EQUAL(f.summary(), "");
}

BOOST_AUTO_TEST_CASE(match_needs_one_and_ignore_needs_none) {
  ExclusionFilter f;
  BOOST_REQUIRE(f.setParam("match_type", "kayak, uuv"));
  BOOST_REQUIRE(f.setParam("ignore_name", "henry"));
  BOOST_REQUIRE(f.setParam("ignore_name", "gilda"));
  BOOST_CHECK(f.passes(contact("abe", "kayak", "")));
  BOOST_CHECK(f.passes(contact("ben", "UUV", "")));  // case does not matter
  BOOST_CHECK(!f.passes(contact("cal", "ship", "")));
  BOOST_CHECK(!f.passes(contact("henry", "kayak", "")));
  BOOST_CHECK(!f.passes(contact("gilda", "kayak", "")));
  // A contact of unknown type fails a match filter.
  BOOST_CHECK(!f.passes(contact("deb", "", "")));
  BOOST_CHECK_EQUAL(f.summary(),
                    "ignore_name=henry,ignore_name=gilda,match_type=kayak,match_type=uuv");
}

// Guide 15.2.3: an unknown value fails an ignore filter only when strict_ignore is true.
BOOST_AUTO_TEST_CASE(strict_ignore_decides_unknown_groups) {
  ExclusionFilter f;
  BOOST_REQUIRE(f.setParam("ignore_group", "motorboat"));
  BOOST_CHECK(f.strictIgnore());  // the default
  BOOST_CHECK(!f.passes(contact("a", "", "motorboat")));
  BOOST_CHECK(f.passes(contact("a", "", "sailboat")));
  BOOST_CHECK(!f.passes(contact("a", "", "")));
  BOOST_REQUIRE(f.setParam("strict_ignore", "false"));
  BOOST_CHECK(f.passes(contact("a", "", "")));
  BOOST_CHECK(!f.passes(contact("a", "", "motorboat")));
}

BOOST_AUTO_TEST_CASE(regions_cover_and_exclude) {
  ExclusionFilter f;
  BOOST_REQUIRE(f.setParam("match_region", "pts={0,0:100,0:100,100:0,100}"));
  BOOST_REQUIRE(f.setParam("match_region", "pts={100,0:200,0:200,100:100,100}"));
  BOOST_REQUIRE(f.setParam("ignore_region", "pts={40,40:60,40:60,60:40,60}"));
  BOOST_CHECK(f.regionPasses(10, 10));
  BOOST_CHECK(f.regionPasses(150, 50));  // the second match region
  BOOST_CHECK(!f.regionPasses(250, 50));
  BOOST_CHECK(!f.regionPasses(50, 50));                       // inside the ignore region
  BOOST_CHECK(!f.setParam("match_region", "pts={0,0:1,1}"));  // not a polygon
  BOOST_CHECK(!f.setParam("nonsense", "x"));
  BOOST_CHECK(ExclusionFilter::isFilterParam("IGNORE_REGION"));
}
