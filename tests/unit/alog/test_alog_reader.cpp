#include <boost/test/unit_test.hpp>
#include <string>

#include "AlogReader.h"
#include "AlogTestFiles.h"

BOOST_AUTO_TEST_CASE(reads_lines_and_logstart) {
  TempFile f("%%%%\n%% LOGSTART           17972247333.25286\n%%%%\n1.0 A src 1 \n2.0 B src x \n");
  AlogReader r;
  BOOST_REQUIRE(r.open(f.str()));
  AlogEntry e;
  BOOST_REQUIRE(r.nextEntry(e));
  BOOST_TEST(e.var == "A");
  BOOST_TEST(r.lineNumber() == 4u);
  BOOST_REQUIRE(r.nextEntry(e));
  BOOST_TEST(e.var == "B");
  BOOST_TEST(!r.nextEntry(e));
  BOOST_REQUIRE(r.logStart().has_value());
  BOOST_TEST(*r.logStart() == 17972247333.25286);
  BOOST_TEST(r.firstBadLine() == 0u);
}

BOOST_AUTO_TEST_CASE(lines_longer_than_a_block) {
  const std::string big(9 << 20, 'x');  // spans three of the reader's 4 MB blocks
  TempFile f("1.0 A src " + big + "\n2.0 B src y\n");
  AlogReader r;
  BOOST_REQUIRE(r.open(f.str()));
  AlogEntry e;
  BOOST_REQUIRE(r.nextEntry(e));
  BOOST_TEST(e.value.size() == big.size());
  BOOST_REQUIRE(r.nextEntry(e));
  BOOST_TEST(e.var == "B");
}

BOOST_AUTO_TEST_CASE(every_line_survives_block_boundaries) {
  std::string text;
  for (int i = 0; i < 400000; ++i) text += std::to_string(i) + ".5 VAR_" + std::to_string(i % 7) + " src v \n";
  TempFile f(text);
  AlogReader r;
  BOOST_REQUIRE(r.open(f.str()));
  AlogEntry e;
  int n = 0;
  bool in_order = true;
  while (r.nextEntry(e)) {
    in_order = in_order && e.timestamp == n + 0.5 && e.var == "VAR_" + std::to_string(n % 7);
    ++n;
  }
  BOOST_TEST(n == 400000);
  BOOST_TEST(in_order);
  BOOST_TEST(r.firstBadLine() == 0u);
}

BOOST_AUTO_TEST_CASE(truncated_last_line_is_bad) {
  TempFile f("1.0 A src 1 \n2.0 B src 2 \n3.0 C sr");
  AlogReader r;
  BOOST_REQUIRE(r.open(f.str()));
  AlogEntry e;
  int entries = 0;
  while (r.nextEntry(e)) ++entries;
  BOOST_TEST(entries == 2);
  BOOST_TEST(r.firstBadLine() == 3u);
}

BOOST_AUTO_TEST_CASE(garbage_in_the_middle_is_skipped_and_reported) {
  TempFile f("1.0 A src 1 \n\x01\x02 zz\n2.0 B src 2 \nnot a line\n");
  AlogReader r;
  BOOST_REQUIRE(r.open(f.str()));
  AlogEntry e;
  int entries = 0;
  while (r.nextEntry(e)) ++entries;
  BOOST_TEST(entries == 2);
  BOOST_TEST(r.firstBadLine() == 2u);
  BOOST_TEST(r.badLineCount() == 2u);
}

BOOST_AUTO_TEST_CASE(missing_file_fails_to_open) {
  AlogReader r;
  BOOST_TEST(!r.open("/nonexistent/file.alog"));
  BOOST_TEST(!r.error().empty());
}
