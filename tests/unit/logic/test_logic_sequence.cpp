// LogicSequence as pMissionEval builds it (add(), from its configuration) and as alogeval
// does (parse(), from a criteria file).
#include <boost/test/unit_test.hpp>
#include <sstream>

#include "LogicSequence.h"

namespace {
LogicCondition cond(const std::string& text) {
  auto parsed = LogicCondition::parse(text);
  BOOST_REQUIRE_MESSAGE(parsed.ok(), text + ": " + parsed.error.describe());
  return *parsed.condition;
}

LogicSequence parsed(const std::string& text) {
  std::istringstream in(text);
  LogicSequence s;
  std::string error;
  BOOST_REQUIRE_MESSAGE(s.parse(in, error), error);
  return s;
}
}  // namespace

BOOST_AUTO_TEST_CASE(single_aspect_waits_for_lead_then_grades) {
  LogicSequence seq;
  seq.add(ConditionKind::Lead, cond("ARRIVED = true"));
  seq.add(ConditionKind::Pass, cond("ODOMETRY < 1500"));
  seq.add(ConditionKind::Pass, cond("FOUND_OBJECT = true"));
  seq.add(ConditionKind::Fail, cond("COLLISIONS > 0"));
  BOOST_TEST(seq.aspects().size() == 1u);
  LogicValueMap v;
  v.set("ODOMETRY", 1200.0);
  v.set("FOUND_OBJECT", "true");
  v.set("COLLISIONS", 0.0);
  BOOST_TEST(!seq.update(v));
  BOOST_TEST((seq.grade() == MissionGrade::Pending));
  BOOST_TEST(seq.checkStatus() == "unmet_lead_cond: [ARRIVED = true]");
  BOOST_TEST(seq.aspectStatus(0) == "current");
  v.set("ARRIVED", "true");
  BOOST_TEST(seq.update(v));
  BOOST_TEST((seq.grade() == MissionGrade::Pass));
  BOOST_TEST(seq.checkStatus() == "pass");
  BOOST_TEST(!seq.update(v));  // settled once only
}

BOOST_AUTO_TEST_CASE(fail_condition_or_unmet_pass_condition_fails) {
  for (bool collide : {true, false}) {
    LogicSequence seq;
    seq.add(ConditionKind::Lead, cond("ARRIVED = true"));
    seq.add(ConditionKind::Pass, cond("ODOMETRY < 1500"));
    seq.add(ConditionKind::Fail, cond("COLLISIONS > 0"));
    LogicValueMap v;
    v.set("ARRIVED", "true");
    v.set("ODOMETRY", collide ? 100.0 : 2000.0);
    v.set("COLLISIONS", collide ? 1.0 : 0.0);
    BOOST_TEST(seq.update(v));
    BOOST_TEST((seq.grade() == MissionGrade::Fail));
    BOOST_TEST(seq.checkStatus() == (collide
                                         ? "fail: aspect 0: met_fail_cond: [COLLISIONS > 0]"
                                         : "fail: aspect 0: unmet_pass_cond: [ODOMETRY < 1500]"));
  }
}

BOOST_AUTO_TEST_CASE(multi_part_test_goes_aspect_by_aspect) {
  // Guide ch. 67.3.3: three aspects, order of the lines significant.
  LogicSequence seq;
  seq.add(ConditionKind::Lead, cond("ARRIVED_MID = true"));
  seq.add(ConditionKind::Pass, cond("ODOMETRY < 500"));
  seq.add(ConditionKind::Lead, cond("LOITER_FINISH = true"));
  seq.add(ConditionKind::Pass, cond("ODOMETRY < 1000"));
  seq.add(ConditionKind::Lead, cond("ARRIVED = true"));
  seq.add(ConditionKind::Pass, cond("ODOMETRY < 1500"));
  BOOST_REQUIRE(seq.aspects().size() == 3u);
  LogicValueMap v;
  v.set("ODOMETRY", 400.0);
  v.set("ARRIVED_MID", "true");
  BOOST_TEST(!seq.update(v));
  BOOST_TEST(seq.currentIndex() == 1u);
  BOOST_TEST(seq.aspectStatus(0) == "pass");
  BOOST_TEST(seq.aspectStatus(1) == "current");
  BOOST_TEST(seq.aspectStatus(2) == "pending");
  v.set("ODOMETRY", 900.0);
  v.set("LOITER_FINISH", "true");
  BOOST_TEST(!seq.update(v));
  v.set("ODOMETRY", 1400.0);
  v.set("ARRIVED", "true");
  BOOST_TEST(seq.update(v));
  BOOST_TEST((seq.grade() == MissionGrade::Pass));
  BOOST_TEST(seq.variables() ==
                 (std::vector<std::string>{"ARRIVED_MID", "ODOMETRY", "LOITER_FINISH", "ARRIVED"}),
             boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(several_leads_in_a_row_are_one_aspect_and_one_instant_may_settle_all) {
  LogicSequence seq;
  seq.add(ConditionKind::Lead, cond("A = 1"));
  seq.add(ConditionKind::Lead, cond("B = 1"));
  seq.add(ConditionKind::Pass, cond("C = 1"));
  seq.add(ConditionKind::Lead, cond("D = 1"));
  BOOST_REQUIRE(seq.aspects().size() == 2u);
  LogicValueMap v;
  v.set("A", 1.0);
  BOOST_TEST(!seq.update(v));
  BOOST_TEST(seq.checkStatus() == "unmet_lead_cond: [B = 1]");
  v.set("B", 1.0);
  v.set("C", 1.0);
  v.set("D", 1.0);
  BOOST_TEST(seq.update(v));
  BOOST_TEST((seq.grade() == MissionGrade::Pass));
}

BOOST_AUTO_TEST_CASE(a_failed_early_aspect_ends_the_sequence) {
  LogicSequence seq;
  seq.add(ConditionKind::Lead, cond("CYCLE_FLAG = 1"));
  seq.add(ConditionKind::Pass, cond("WPT_FLAG = 5"));
  seq.add(ConditionKind::Lead, cond("ARRIVED = true"));
  LogicValueMap v;
  v.set("CYCLE_FLAG", 1.0);
  v.set("WPT_FLAG", 4.0);
  BOOST_TEST(seq.update(v));
  BOOST_TEST((seq.grade() == MissionGrade::Fail));
  BOOST_TEST(seq.aspectStatus(1) == "pending");
  BOOST_TEST(std::string(gradeText(seq.grade())) == "fail");
}

BOOST_AUTO_TEST_CASE(empty_sequence_never_settles) {
  LogicSequence seq;
  LogicValueMap v;
  BOOST_TEST(seq.empty());
  BOOST_TEST(!seq.update(v));
  BOOST_TEST((seq.grade() == MissionGrade::Pending));
  BOOST_TEST(seq.aspectStatus(5) == "");
}

// alogeval's criteria files: the guide's Alpha end-flag criteria, two aspects in file order.
BOOST_AUTO_TEST_CASE(parsed_aspects_pass_in_sequence) {
  LogicSequence s = parsed(
      "lead_condition = WC_FLAG = 3\npass_condition = EFLAG = 0\n"
      "lead_condition = WC_FLAG = 4\npass_condition = EFLAG = 0\n");
  BOOST_TEST(s.variables() == (std::vector<std::string>{"WC_FLAG", "EFLAG"}));
  LogicValueMap v;
  v.set("EFLAG", 0.0);
  v.set("WC_FLAG", 1.0);
  s.update(v);
  BOOST_TEST(s.currentIndex() == 0u);
  v.set("WC_FLAG", 3.0);
  s.update(v);
  BOOST_TEST(s.currentIndex() == 1u);
  BOOST_TEST(!s.evaluated());
  v.set("WC_FLAG", 4.0);
  s.update(v);
  BOOST_TEST(s.evaluated());
  BOOST_TEST(s.satisfied());
}

BOOST_AUTO_TEST_CASE(unpublished_variables_fail_pass_conditions) {
  LogicSequence s = parsed("lead_condition = GO = true\npass_condition = EFLAG != 1\n");
  LogicValueMap v;
  v.set("GO", "true");
  s.update(v);
  BOOST_TEST(s.evaluated());
  BOOST_TEST(!s.satisfied());
}

BOOST_AUTO_TEST_CASE(parsed_fail_conditions_and_errors) {
  LogicSequence s = parsed("pass_condition = A = 1\nfail_condition = B = 1\n");
  LogicValueMap v;
  v.set("A", 1.0);
  v.set("B", 1.0);
  s.update(v);
  BOOST_TEST((s.grade() == MissionGrade::Fail));
  std::istringstream bad("lead_condition = (A = 1\n");
  LogicSequence t;
  std::string error;
  BOOST_TEST(!t.parse(bad, error));
  BOOST_TEST(error.find("line 1") == 0u);
  std::istringstream unknown("bogus = 1\n");
  BOOST_TEST(!t.parse(unknown, error));
}
