#include <boost/test/unit_test.hpp>
#include <sstream>

#include "AlogReader.h"
#include "AlogSorter.h"
#include "AlogTestFiles.h"
#include "OutputBuffer.h"

namespace {

std::string sortLog(const std::string& log, size_t cache, SortTally* tally = nullptr) {
  TempFile in(log), out;
  AlogReader first, second;
  BOOST_REQUIRE(first.open(in.str()));
  BOOST_REQUIRE(second.open(in.str()));
  OutputBuffer buffer;
  BOOST_REQUIRE(buffer.openFile(out.str()));
  AlogSorter sorter(SortOptions{cache});
  sorter.sort(first, second, buffer);
  buffer.close();
  if (tally) *tally = sorter.tally();
  return out.read();
}

}  // namespace

BOOST_AUTO_TEST_CASE(sorts_within_the_cache) {
  const std::string out = sortLog("%% LOGSTART 1\n2.0 B s 2\n1.0 A s 1\n3.0 C s 3\n", 10);
  BOOST_TEST(out == "%% LOGSTART 1\n1.0 A s 1\n2.0 B s 2\n3.0 C s 3\n");
}

BOOST_AUTO_TEST_CASE(entries_older_than_the_cache_are_merged_in) {
  // With a cache of 1, "0.5 LATE" arrives after 1.0..4.0 have already left.
  SortTally t;
  const std::string out =
      sortLog("1.0 A s 1\n2.0 B s 2\n3.0 C s 3\n4.0 D s 4\n0.5 LATE s x\n5.0 E s 5\n", 1, &t);
  BOOST_TEST(out == "0.5 LATE s x\n1.0 A s 1\n2.0 B s 2\n3.0 C s 3\n4.0 D s 4\n5.0 E s 5\n");
  BOOST_TEST(t.held_aside == 1u);
  BOOST_TEST(t.entries == 6u);
}

BOOST_AUTO_TEST_CASE(equal_times_keep_file_order) {
  const std::string out = sortLog("1.0 X s first\n1.0 X s second\n0.5 Y s y\n", 2);
  BOOST_TEST(out == "0.5 Y s y\n1.0 X s first\n1.0 X s second\n");
}

BOOST_AUTO_TEST_CASE(check_lists_adjacent_pairs) {
  TempFile in("1.0 A s 1\n0.5 B s 2\n2.0 C s 3\n");
  AlogReader reader;
  BOOST_REQUIRE(reader.open(in.str()));
  AlogSorter sorter(SortOptions{});
  std::ostringstream os;
  sorter.check(reader, os);
  BOOST_TEST(os.str() == "Out-of-order pair detected: \n  1.0 A s 1\n  0.5 B s 2\n");
  BOOST_TEST(sorter.tally().out_of_order_pairs == 1u);
}
