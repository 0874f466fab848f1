#include <boost/test/unit_test.hpp>

#include "AlogReader.h"
#include "AlogRemover.h"
#include "AlogTestFiles.h"
#include "OutputBuffer.h"

namespace {

std::string removeFrom(const std::string& log, RemoveOptions options, FilterTally* tally = nullptr,
                       uint64_t* bad_line = nullptr) {
  TempFile in(log), out;
  AlogReader reader;
  BOOST_REQUIRE(reader.open(in.str()));
  OutputBuffer buffer;
  BOOST_REQUIRE(buffer.openFile(out.str()));
  AlogRemover remover(std::move(options));
  remover.run(reader, buffer);
  buffer.close();
  if (tally) *tally = remover.tally();
  if (bad_line) *bad_line = reader.firstBadLine();
  return out.read();
}

}  // namespace

BOOST_AUTO_TEST_CASE(removes_named_variables_and_prefixes) {
  RemoveOptions o;
  o.patterns.add("NAV_*");
  FilterTally t;
  const std::string out = removeFrom(kSmallLog, o, &t);
  BOOST_TEST(out.find("NAV_") == std::string::npos);
  BOOST_TEST(out.find("%% LOGSTART") != std::string::npos);
  BOOST_TEST(t.lines_dropped == 4u);
  // The header's five lines count as retained, as in the original's report.
  BOOST_TEST(t.lines_kept == 5u + 3u);
  BOOST_TEST(t.kept_vars.size() == 2u);  // DEPLOY, WFLAG: DB_TIME at -1 is no entry to it
}

BOOST_AUTO_TEST_CASE(removes_by_value_type) {
  RemoveOptions strings;
  strings.strings = true;
  const std::string a = removeFrom(kSmallLog, strings);
  BOOST_TEST(a.find("DEPLOY") == std::string::npos);
  BOOST_TEST(a.find("NAV_X") != std::string::npos);
  RemoveOptions numbers;
  numbers.numbers = true;
  const std::string b = removeFrom(kSmallLog, numbers);
  BOOST_TEST(b.find("NAV_X") == std::string::npos);
  BOOST_TEST(b.find("WFLAG") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(clean_drops_malformed_negative_and_valueless_lines) {
  const std::string log = std::string(kSmallLog) +
                          "garbage here\n5.0 NOVALUE src\n5.5 BLANKVALUE src   \n6.0 OK src 1 \n";
  RemoveOptions o;
  o.clean = true;
  uint64_t bad = 0;
  FilterTally t;
  const std::string out = removeFrom(log, o, &t, &bad);
  BOOST_TEST(out.find("garbage") == std::string::npos);
  BOOST_TEST(out.find("NOVALUE") == std::string::npos);
  BOOST_TEST(out.find("DB_TIME") == std::string::npos);  // stamped before the log's start
  // A value of blanks is a 4th column: the original keeps such lines (IVPHELM_MODESET).
  BOOST_TEST(out.find("BLANKVALUE") != std::string::npos);
  BOOST_TEST(out.find("6.0 OK") != std::string::npos);
  BOOST_TEST(out.find("%% LOGSTART") != std::string::npos);
  BOOST_TEST(t.lines_dropped == 3u);
  BOOST_TEST(bad == 13u);  // still known to the reader, the tool decides
}

BOOST_AUTO_TEST_CASE(value_types_leave_negative_times_alone) {
  RemoveOptions o;
  o.numbers = true;
  FilterTally t;
  const std::string out = removeFrom(kSmallLog, o, &t);
  // DB_TIME's number at -1 is no entry to the original: passed through, not judged.
  BOOST_TEST(out.find("DB_TIME") != std::string::npos);
  BOOST_TEST(t.kept_vars.count("DB_TIME") == 0u);
}
