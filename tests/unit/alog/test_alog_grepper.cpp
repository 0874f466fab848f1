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
  const std::string out = dataLines(grep(o, &t));
  BOOST_TEST(t.resorts == 1u);
  BOOST_TEST(t.lines_kept == 3u);
  BOOST_TEST(out.find("2.50000") < out.find("3.00000"));
}

BOOST_AUTO_TEST_CASE(columns_subpattern_and_final) {
  GrepOptions o;
  o.patterns.add("WFLAG");
  BOOST_REQUIRE(parseGrepColumns("time:val", o.columns));
  o.subpattern = "waypoints";
  BOOST_TEST(grep(o) == "2.50000 1\n");
  GrepOptions f;
  f.patterns.add("NAV_X");
  BOOST_REQUIRE(parseGrepColumns("val", f.columns));
  f.pick = GrepPick::Final;
  BOOST_TEST(grep(f) == "2.00000\n");
  f.pick = GrepPick::First;
  f.separator = ',';
  BOOST_REQUIRE(parseGrepColumns("time:var", f.columns));
  BOOST_TEST(grep(f) == "1.00000,NAV_X\n");
  std::vector<GrepColumn> bad;
  BOOST_TEST(!parseGrepColumns("time:bogus", bad));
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
}
