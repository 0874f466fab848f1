#include <boost/test/unit_test.hpp>
#include <sstream>

#include "AlogReader.h"
#include "AlogScanner.h"
#include "AlogTestFiles.h"
#include "ScanReport.h"

namespace {

AlogScanner scan(ScanOptions options = {}) {
  TempFile in(kSmallLog);
  AlogReader reader;
  BOOST_REQUIRE(reader.open(in.str()));
  AlogScanner scanner(options);
  AlogEntry e;
  while (reader.nextEntry(e)) scanner.add(e);
  return scanner;
}

const VarScanStats* find(const AlogScanner& s, const std::string& var) {
  for (const auto& v : s.vars()) {
    if (v.var == var) return &v;
  }
  return nullptr;
}

}  // namespace

BOOST_AUTO_TEST_CASE(tallies_per_variable) {
  const AlogScanner s = scan();
  BOOST_TEST(find(s, "DB_TIME") == nullptr);  // the first entry is not counted (original)
  const VarScanStats* x = find(s, "NAV_X");
  BOOST_REQUIRE(x);
  BOOST_TEST(x->lines == 3u);
  BOOST_TEST(x->start == 1.0);
  BOOST_TEST(x->stop == 3.0);
  // variable + source + raw value, per line
  BOOST_TEST(x->chars == 3u * (5 + 13 + 13));
}

BOOST_AUTO_TEST_CASE(helm_iteration_is_dropped_from_sources) {
  const AlogScanner s = scan();
  const VarScanStats* w = find(s, "WFLAG");
  BOOST_REQUIRE(w);
  BOOST_TEST(w->sources.front() == "pHelmIvP:waypt_survey");
  const AlogScanner n = scan(ScanOptions{true});
  BOOST_TEST(find(n, "WFLAG")->sources.front() == "pHelmIvP");
}

BOOST_AUTO_TEST_CASE(report_groups_by_source) {
  const AlogScanner s = scan();
  std::ostringstream os;
  ScanReportOptions o;
  o.colors = false;
  printScanReport(os, s, o);
  const std::string r = os.str();
  BOOST_TEST(r.find("DEPLOY") < r.find("WFLAG"));
  BOOST_TEST(r.find("WFLAG") < r.find("NAV_X"));
  BOOST_TEST(r.find("Total variables: 4") != std::string::npos);
  BOOST_TEST(r.find("Start/Stop Time: 1.00 / 4.00") != std::string::npos);
  ScanSort sort;
  BOOST_TEST(parseScanSort("lines", sort));
  BOOST_TEST(!parseScanSort("bogus", sort));
}
