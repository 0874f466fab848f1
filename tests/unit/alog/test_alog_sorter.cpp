#include <boost/test/unit_test.hpp>
#include <sstream>

#include "AlogReader.h"
#include "AlogSorter.h"
#include "AlogTestFiles.h"
#include "OutputBuffer.h"
#include "StableTimeSort.h"

namespace {

std::string sortLog(const std::string& log, size_t cache, SortTally* tally = nullptr) {
  TempFile in(log), out;
  AlogReader reader;
  BOOST_REQUIRE(reader.open(in.str()));
  OutputBuffer buffer;
  BOOST_REQUIRE(buffer.openFile(out.str()));
  AlogSorter sorter(SortOptions{cache});
  sorter.sort(reader, buffer);
  buffer.close();
  if (tally) *tally = sorter.tally();
  return out.read();
}

// stableTimeSort of every entry, as text.
std::string fullSort(const std::string& log, size_t cache) {
  TempFile in(log);
  AlogReader first, second;
  BOOST_REQUIRE(first.open(in.str()));
  BOOST_REQUIRE(second.open(in.str()));
  std::string out;
  StableTimeSortHooks hooks;
  hooks.select = [](const AlogEntry& e, std::string& text) {
    text.assign(e.line);
    return true;
  };
  hooks.header = [&](std::string_view line) { out.append(line).push_back('\n'); };
  hooks.emit = [&](double, std::string_view text) { out.append(text).push_back('\n'); };
  stableTimeSort(first, second, hooks, cache);
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(sorts_within_the_cache) {
  SortTally t;
  const std::string out = sortLog("%% LOGSTART 1\n2.0 B s 2\n1.0 A s 1\n3.0 C s 3\n", 10, &t);
  BOOST_TEST(out == "%% LOGSTART 1\n1.0 A s 1\n2.0 B s 2\n3.0 C s 3\n");
  BOOST_TEST(t.resorts == 1u);
}

BOOST_AUTO_TEST_CASE(entries_later_than_the_cache_stay_where_they_fall) {
  // With a cache of 1, "0.5 LATE" arrives after 1.0..3.0 have left: the original writes it
  // next, out of order.
  const std::string out = sortLog("1.0 A s 1\n2.0 B s 2\n3.0 C s 3\n0.5 LATE s x\n5.0 E s 5\n", 1);
  BOOST_TEST(out == "1.0 A s 1\n2.0 B s 2\n0.5 LATE s x\n3.0 C s 3\n5.0 E s 5\n");
}

BOOST_AUTO_TEST_CASE(identical_lines_of_equal_time_are_written_once) {
  SortTally t;
  const std::string out =
      sortLog("1.0 X s a\n1.0 Y s b\n1.0 X s a\n2.0 X s a\n0.9 Z s z\n1.0 Y s b\n", 10, &t);
  BOOST_TEST(out == "0.9 Z s z\n1.0 X s a\n1.0 Y s b\n2.0 X s a\n");
  BOOST_TEST(t.duplicates == 2u);
}

BOOST_AUTO_TEST_CASE(full_sort_merges_late_entries_and_keeps_file_order) {
  const std::string log =
      "1.0 A s 1\n2.0 B s 2\n3.0 C s 3\n4.0 D s 4\n0.5 LATE s x\n"
      "1.0 X s first\n1.0 X s second\n";
  BOOST_TEST(fullSort(log, 1) ==
             "0.5 LATE s x\n1.0 A s 1\n1.0 X s first\n1.0 X s second\n2.0 B s 2\n3.0 C s 3\n"
             "4.0 D s 4\n");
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
