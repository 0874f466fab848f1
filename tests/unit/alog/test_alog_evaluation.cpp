// alogeval's evaluation of a log: a sequence graded from the entries as they come, reading
// stops once the grade is settled, and the --verbose and --show_seq reports.
#include <boost/test/unit_test.hpp>
#include <sstream>

#include "AlogEvaluation.h"
#include "AlogTestFiles.h"

namespace {
LogicSequence sequenceOf(const std::string& criteria) {
  LogicSequence s;
  std::istringstream in(criteria);
  std::string error;
  BOOST_REQUIRE_MESSAGE(s.parse(in, error), error);
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(passes_when_the_lead_comes_and_the_pass_condition_holds) {
  TempFile log(kSmallLog);
  AlogReader reader;
  BOOST_REQUIRE(reader.open(log.str()));
  LogicSequence s = sequenceOf("lead_condition = NAV_Y = 7\npass_condition = NAV_X = 2\n");
  std::ostringstream out;
  evaluateAlog(reader, s, &out);
  BOOST_TEST(s.satisfied());
  const std::string text = out.str();
  BOOST_TEST(text.find("BEGIN ALogEvaluator: Handling ALog File:\n") == 0u);
  // Only the sequence's variables are reported, each with [evaluated,satisfied] (graded).
  BOOST_TEST(text.find("DEPLOY") == std::string::npos);
  BOOST_TEST(text.find("     1.00000      NAV_X  1   [false,false] (0)\n") != std::string::npos);
  // The second "3.00000 NAV_X" has the time of the entry before it: skipped, as the original.
  BOOST_TEST(text.find("     3.00000      NAV_X  2   [false,false] (0)\n     4.00000") !=
             std::string::npos);
  BOOST_TEST(text.find("     4.00000      NAV_Y  7   [true,true]   (1)\nEVALUATION COMPLETE\n") !=
             std::string::npos);
}

BOOST_AUTO_TEST_CASE(reading_stops_at_a_failure) {
  TempFile log(kSmallLog);
  AlogReader reader;
  BOOST_REQUIRE(reader.open(log.str()));
  LogicSequence s = sequenceOf("lead_condition = NAV_X = 2\nfail_condition = DEPLOY = false\n");
  std::ostringstream out;
  evaluateAlog(reader, s, &out);
  BOOST_TEST(s.evaluated());
  BOOST_TEST(!s.satisfied());
  // NAV_X reaches 2 at t=3 with DEPLOY false: failed there; NAV_Y (t=4) is never read.
  BOOST_TEST(out.str().find("NAV_Y") == std::string::npos);
  BOOST_TEST(out.str().find("EVALUATION COMPLETE") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(unsettled_at_the_end_of_the_log_and_quiet_without_verbose) {
  TempFile log(kSmallLog);
  AlogReader reader;
  BOOST_REQUIRE(reader.open(log.str()));
  LogicSequence s = sequenceOf("lead_condition = NAV_X = 99\npass_condition = NAV_Y = 7\n");
  evaluateAlog(reader, s, nullptr);
  BOOST_TEST(!s.evaluated());
  std::ostringstream report;
  printSequenceReport(report, s);
  BOOST_TEST(report.str().find("BEGIN ALogEvaluator LogicTestSequence ========= \n"
                               "LogicTestSequence: Total Aspects:1\nEnabled:   true\n"
                               "Evaluated: false\nSatisfied: false\nStatus:    pending\n"
                               "++++++++++ aspect[0] +++++++++++++\n") == 0u);
  BOOST_TEST(report.str().find("Lead Conditions: (1)  NAV_X = 99\n") != std::string::npos);
  BOOST_TEST(report.str().find("Fail Conditions: (none)\n") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(a_failure_is_reported_with_its_reason) {
  TempFile log(kSmallLog);
  AlogReader reader;
  BOOST_REQUIRE(reader.open(log.str()));
  LogicSequence s = sequenceOf(
      "lead_condition = DEPLOY = false\npass_condition = NAV_X = 5\nfail_condition = NAV_Y = 1\n");
  evaluateAlog(reader, s, nullptr);
  std::ostringstream report;
  printSequenceReport(report, s);
  BOOST_TEST(report.str().find("Status:    unmet_pass_cond: [NAV_X = 5]\n") != std::string::npos);
  // The original sets fail conditions one blank further right.
  BOOST_TEST(report.str().find("Fail Conditions: (1)   NAV_Y = 1\n") != std::string::npos);
  BOOST_TEST(report.str().find("Status(unmet_pass_cond: [NAV_X = 5])\n") != std::string::npos);
}
