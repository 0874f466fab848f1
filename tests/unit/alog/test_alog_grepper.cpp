#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <sstream>

#include "AlogGrepper.h"
#include "AlogReader.h"
#include "AlogTestFiles.h"
#include "OutputBuffer.h"

namespace {

std::string grep(GrepOptions options, FilterTally* tally = nullptr) {
  TempFile in(kSmallLog), out;
  AlogReader reader, second;
  BOOST_REQUIRE(reader.open(in.str()));
  BOOST_REQUIRE(second.open(in.str()));
  OutputBuffer buffer;
  BOOST_REQUIRE(buffer.openFile(out.str()));
  AlogGrepper grepper(options);
  grepper.run(reader, buffer, &second);
  buffer.close();
  if (tally) *tally = grepper.tally();
  return out.read();
}

std::string dataLines(const std::string& text) {
  std::string out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != '%') out += line + "\n";
  }
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(keeps_header_and_matching_variables) {
  GrepOptions o;
  o.patterns.add("NAV_Y");
  o.patterns.add("DEPLOY");
  FilterTally t;
  const std::string out = grep(o, &t);
  BOOST_TEST(out.find("%% LOGSTART") != std::string::npos);
  BOOST_TEST(dataLines(out) ==
             "2.00000         DEPLOY               pHelmIvP:HELM_VAR_INIT false \n"
             "4.00000         NAV_Y                uSimMarineV22   7.00000      \n");
  BOOST_TEST(t.lines_kept == 2u);
  BOOST_TEST(t.lines_dropped == 5u);
  BOOST_TEST(t.kept_vars.size() == 2u);
}

BOOST_AUTO_TEST_CASE(matches_sources_and_prefixes) {
  GrepOptions o;
  o.patterns.add("pHelmIvP");
  BOOST_TEST(dataLines(grep(o)).find("WFLAG") != std::string::npos);
  GrepOptions p;
  p.patterns.add("NAV_*");
  FilterTally t;
  grep(p, &t);
  BOOST_TEST(t.lines_kept == 4u);
}

BOOST_AUTO_TEST_CASE(sort_and_duplicates) {
  GrepOptions o;
  o.patterns.add("NAV_X");
  o.patterns.add("WFLAG");
  o.sort = o.remove_duplicates = true;
  FilterTally t;
  const std::string all = grep(o, &t);
  const std::string out = dataLines(all);
  BOOST_TEST(t.resorts == 1u);
  BOOST_TEST(t.lines_kept == 3u);
  BOOST_TEST(out.find("2.50000") < out.find("3.00000"));
  // The closing banner repeats the first: the original's -d drops it too.
  BOOST_TEST(std::count(all.begin(), all.end(), '%') == 59 + 6);
}

BOOST_AUTO_TEST_CASE(duplicates_need_sorting) {
  GrepOptions o;
  o.patterns.add("NAV_X");
  o.remove_duplicates = true;
  FilterTally t;
  grep(o, &t);
  BOOST_TEST(t.lines_kept == 3u);  // the repeated "3.00000 NAV_X" stays, as in the original
}

BOOST_AUTO_TEST_CASE(no_comments_counts_the_header_as_excluded) {
  GrepOptions o;
  o.patterns.add("DEPLOY");
  o.header = false;
  o.count_comments = true;
  FilterTally t;
  const std::string out = grep(o, &t);
  BOOST_TEST(out.find('%') == std::string::npos);
  BOOST_TEST(t.lines_dropped == 6u + 5u);
}

BOOST_AUTO_TEST_CASE(gap_and_len_variables_need_gl) {
  const std::string log = std::string(kSmallLog) +
                          "5.00000         PNR_POST_GAP         pNodeReporter   0.50000      \n";
  TempFile in(log), out;
  for (bool gl : {false, true}) {
    GrepOptions o;
    o.patterns.add("PNR_POST_GAP");
    o.gap_lines = gl;
    AlogReader reader;
    BOOST_REQUIRE(reader.open(in.str()));
    OutputBuffer buffer;
    BOOST_REQUIRE(buffer.openFile(out.str()));
    AlogGrepper grepper(o);
    grepper.run(reader, buffer);
    buffer.close();
    BOOST_TEST(grepper.tally().lines_kept == (gl ? 1u : 0u));
  }
}

BOOST_AUTO_TEST_CASE(columns_subpattern_and_final) {
  GrepOptions o;
  o.patterns.add("WFLAG");
  BOOST_REQUIRE(parseGrepColumns("time:val", o.columns));
  o.subpattern = {"waypoints"};
  BOOST_TEST(grep(o) == "2.50000 1\n");
  o.subpattern = {"x", "waypoints"};
  o.keep_keys = true;
  BOOST_TEST(grep(o) == "2.50000 x=2, waypoints=1\n");
  // The original compares lower-case keys only: an upper-case pattern finds nothing and the
  // whole value is printed.
  o.subpattern = {"X"};
  o.keep_keys = false;
  BOOST_TEST(grep(o) == "2.50000 waypoints=1,x=2\n");
  GrepOptions f;
  f.patterns.add("NAV_X");
  BOOST_REQUIRE(parseGrepColumns("val", f.columns));
  f.pick = GrepPick::Final;
  BOOST_TEST(grep(f) == "2.00000\n");
  f.pick = GrepPick::First;
  f.separator = ',';
  BOOST_REQUIRE(parseGrepColumns("time:var", f.columns));
  BOOST_TEST(grep(f) == "1.00000,NAV_X\n");
  // A format naming the source prints the source alone, as the original does.
  BOOST_REQUIRE(parseGrepColumns("time:var:src", f.columns));
  BOOST_TEST(grep(f) == "uSimMarineV22\n");
  BOOST_REQUIRE(parseGrepColumns("time:src:val", f.columns));
  BOOST_TEST(grep(f) == "1.00000,uSimMarineV22,1.00000\n");
  std::vector<GrepColumn> bad;
  BOOST_TEST(!parseGrepColumns("time:bogus", bad));
}

BOOST_AUTO_TEST_CASE(data_modes_keep_one_entry_per_time) {
  GrepOptions o;
  o.patterns.add("NAV_*");
  BOOST_REQUIRE(parseGrepColumns("time:var:val", o.columns));
  // 3.0 NAV_X twice in a row: the second goes; 4.0 NAV_Y has a time of its own.
  BOOST_TEST(grep(o) == "1.00000 NAV_X 1.00000\n3.00000 NAV_X 2.00000\n4.00000 NAV_Y 7.00000\n");
}

BOOST_AUTO_TEST_CASE(sorted_data_modes_keep_every_entry_in_time_order) {
  GrepOptions o;
  o.patterns.add("NAV_X");
  o.patterns.add("WFLAG");
  o.sort = true;
  BOOST_REQUIRE(parseGrepColumns("time:var", o.columns));
  BOOST_TEST(grep(o) == "1.00000 NAV_X\n2.50000 WFLAG\n3.00000 NAV_X\n3.00000 NAV_X\n");
}

BOOST_AUTO_TEST_CASE(report_layout) {
  FilterTally t;
  t.lines_kept = 1916;
  t.lines_dropped = 62606;
  t.chars_kept = 126456;
  t.chars_dropped = 6733070;
  t.kept_vars = {"NAV_X", "NAV_Y"};
  std::ostringstream os;
  printFilterReport(os, t, false);
  BOOST_TEST(os.str() ==
             "  Total lines retained: 1916 (2.97%)\n"
             "  Total lines excluded: 62606 (97.03%)\n"
             "  Total chars retained: 126456 (1.84%)\n"
             "  Total chars excluded: 6733070 (98.16%)\n"
             "    Variables retained: (2) NAV_X, NAV_Y\n");
  std::ostringstream rm;
  t.resorts = 3;
  t.kept_vars.clear();
  printFilterReport(rm, t, true, DroppedWord::Deleted);
  BOOST_TEST(rm.str() ==
             "  Total re-sorts: 3\n"
             "  Total lines retained: 1916 (2.97%)\n"
             "   Total lines deleted: 62606 (97.03%)\n"
             "  Total chars retained: 126456 (1.84%)\n"
             "   Total chars deleted: 6733070 (98.16%)\n"
             "    Variables retained: (0) \n");
}
