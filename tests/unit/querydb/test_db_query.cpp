// DBQuery: pass and fail conditions over the DB's values, the verdict, and the report in the
// layout of the original's uQueryDB appcasts (as its Alpha log shows them).
#include <boost/test/unit_test.hpp>

#include "DBQuery.h"

namespace {
DBQuery query(const std::vector<std::string>& pass, const std::vector<std::string>& fail = {}) {
  DBQuery q;
  std::string why;
  for (const auto& c : pass) BOOST_REQUIRE_MESSAGE(q.addPassCondition(c, why), why);
  for (const auto& c : fail) BOOST_REQUIRE_MESSAGE(q.addFailCondition(c, why), why);
  return q;
}
}  // namespace

BOOST_AUTO_TEST_CASE(pass_needs_every_pass_condition_and_no_fail_condition) {
  DBQuery q = query({"DEPLOY = false", "IVPHELM_STATE = DRIVE"}, {"BHV_ERROR != \"\""});
  BOOST_TEST(q.evaluate().text == "fail: DEPLOY = false");
  BOOST_TEST((q.evaluate().verdict == DBQuery::Verdict::NotYet));
  q.onValue("DEPLOY", std::string("false"));
  BOOST_TEST(q.evaluate().text == "fail: IVPHELM_STATE = DRIVE");
  q.onValue("IVPHELM_STATE", std::string("DRIVE"));
  BOOST_TEST(q.evaluate().text == "pass");
  BOOST_TEST((q.evaluate().verdict == DBQuery::Verdict::Pass));
  q.onValue("BHV_ERROR", std::string("MissingDecVars"));
  BOOST_TEST(q.evaluate().text == "fail: BHV_ERROR != \"\"");
  BOOST_TEST((q.evaluate().verdict == DBQuery::Verdict::Fail));
}

BOOST_AUTO_TEST_CASE(numbers_and_the_variables_to_subscribe) {
  DBQuery q = query({"(NAV_X > 5) and (NAV_Y < $(LIMIT))"}, {"NAV_X > 100"});
  q.addCheckVar("DB_UPTIME");
  q.addCheckVar("NAV_X");
  BOOST_TEST(q.variables() == (std::vector<std::string>{"NAV_X", "NAV_Y", "LIMIT", "DB_UPTIME"}),
             boost::test_tools::per_element());
  q.onValue("NAV_X", 6.0);
  q.onValue("NAV_Y", 1.0);
  q.onValue("LIMIT", 2.0);
  BOOST_TEST(q.evaluate().text == "pass");
  BOOST_TEST(DBQuery().evaluate().text == "pass");  // nothing to check
  std::string why;
  BOOST_TEST(!DBQuery().addPassCondition("DEPLOY = = true", why));
  BOOST_TEST(why.find("bad logic condition") == 0u);
}

BOOST_AUTO_TEST_CASE(the_report_is_laid_out_as_the_originals) {
  DBQuery q = query({"DEPLOY = false", "IVPHELM_STATE = DRIVE"});
  q.onValue("IVPHELM_STATE", std::string("DRIVE"));
  q.onValue("DEPLOY", std::string("false"));
  DBQuery::ReportState s;
  s.host = "localhost";
  s.port = 9710;
  s.start_time = 17972247810.12822;
  s.now = 17972247810.33026;
  s.exit_value = 0;
  const std::string expected =
      "Config:\n"
      "  m_sServerHost: localhost\n"
      "  m_lServErport: 9710\n"
      "  Max Time:      n/a\n"
      "State:           \n"
      "  Start Time:    17972247810.12822\n"
      "  Curr Time:     17972247810.33026\n"
      "  Elapsed Time:  n/a\n"
      "  Exit Value:    0\n"
      "Config (pass/fail):\n"
      "  pass_conditions: 2\n"
      "  fail_conditions: 0\n"
      "Result: pass\n"
      "\n"
      "\n"
      "InfoBuffer: (pass condition vars)            \n"
      "============================================ \n"
      "       DEPLOY  false\n"
      "IVPHELM_STATE  DRIVE\n"
      "\n"
      "InfoBuffer: (fail condition vars)            \n"
      "============================================ \n"
      "       DEPLOY  false\n"
      "IVPHELM_STATE  DRIVE\n"
      "\n"
      "InfoBuffer: (check vars)                     \n"
      "============================================ \n"
      "<empty>\n"
      "\n";
  BOOST_TEST(q.report(s) == expected);
}

BOOST_AUTO_TEST_CASE(a_report_before_any_value_and_with_a_time_limit) {
  DBQuery q = query({"IVPHELM_STATE = PARK"});
  DBQuery::ReportState s;
  s.host = "localhost";
  s.port = 9000;
  s.max_time = 30;
  s.start_time = 100;
  s.now = 112.5;
  const std::string r = q.report(s);
  BOOST_TEST(r.find("  Max Time:      30\n") != std::string::npos, r);
  BOOST_TEST(r.find("  Elapsed Time:  12.50\n") != std::string::npos, r);
  BOOST_TEST(r.find("  Exit Value:    -1\n") != std::string::npos, r);
  BOOST_TEST(r.find("Result: fail: IVPHELM_STATE = PARK\n") != std::string::npos, r);
  BOOST_TEST(r.find("============================================ \n<empty>\n") !=
             std::string::npos);
}
