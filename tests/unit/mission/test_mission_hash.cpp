#include <boost/test/unit_test.hpp>
#include <regex>
#include <set>

#include "MissionHash.h"

BOOST_AUTO_TEST_CASE(reads_the_guides_example) {
  const auto h = MissionHash::fromPosting("mhash=250117-1614B-MEEK-EROS,utc=1737148477.26");
  BOOST_TEST(h.hash == "250117-1614B-MEEK-EROS");
  BOOST_TEST(h.utc == "1737148477.26");
  BOOST_TEST(h.shortForm() == "MEEK-EROS");
  BOOST_TEST(h.longShort() == "B-MEEK-EROS");
  BOOST_TEST(h.posting() == "mhash=250117-1614B-MEEK-EROS,utc=1737148477.26");
}

BOOST_AUTO_TEST_CASE(odd_postings_do_not_break_it) {
  const auto bare = MissionHash::fromPosting("K-POSH-TIME");
  BOOST_TEST(bare.hash == "K-POSH-TIME");
  BOOST_TEST(bare.shortForm() == "POSH-TIME");
  BOOST_TEST(bare.longShort() == "K-POSH-TIME");
  const auto word = MissionHash::fromPosting("nonsense");
  BOOST_TEST(word.shortForm() == "nonsense");
  BOOST_TEST(word.longShort() == "nonsense");
  const auto empty = MissionHash::fromPosting("");
  BOOST_TEST(empty.shortForm() == "");
  BOOST_TEST(MissionHash::fromPosting("mhash=-,utc=").longShort() == "-");
}

BOOST_AUTO_TEST_CASE(generates_date_time_letter_and_two_words) {
  std::mt19937 rng(7);
  const double t = 1738020397.43;
  const auto h = MissionHash::generate(t, rng);
  BOOST_TEST(std::regex_match(h.hash, std::regex(R"(\d{6}-\d{4}[A-Z]-[A-Z]{4}-[A-Z]{4})")), h.hash);
  BOOST_TEST(h.utc == "1738020397.43");
  BOOST_TEST(MissionHash::fromPosting(h.posting()).hash == h.hash);
  std::set<std::string> seen;
  for (int i = 0; i < 50; ++i) seen.insert(MissionHash::generate(t, rng).hash);
  BOOST_TEST(seen.size() > 45u);  // random enough that reruns are told apart
}
