#define BOOST_TEST_MODULE test_logic_test_sequence
#include <boost/test/unit_test.hpp>
#include <sstream>

#include "LogicTestSequence.h"

namespace {

LogicTestSequence parsed(const std::string& text) {
  std::istringstream in(text);
  LogicTestSequence s;
  std::string error;
  BOOST_REQUIRE_MESSAGE(s.parse(in, error), error);
  return s;
}

}  // namespace

// The guide's Alpha end-flag criteria: two aspects in file order.
BOOST_AUTO_TEST_CASE(aspects_pass_in_sequence) {
  LogicTestSequence s = parsed(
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
  LogicTestSequence s = parsed("lead_condition = GO = true\npass_condition = EFLAG != 1\n");
  LogicValueMap v;
  v.set("GO", "true");
  s.update(v);
  BOOST_TEST(s.evaluated());
  BOOST_TEST(!s.satisfied());
}

BOOST_AUTO_TEST_CASE(fail_conditions_and_errors) {
  LogicTestSequence s = parsed("pass_condition = A = 1\nfail_condition = B = 1\n");
  LogicValueMap v;
  v.set("A", 1.0);
  v.set("B", 1.0);
  s.update(v);
  BOOST_TEST(static_cast<int>(s.status()) == static_cast<int>(TestStatus::Fail));
  std::istringstream bad("lead_condition = (A = 1\n");
  LogicTestSequence t;
  std::string error;
  BOOST_TEST(!t.parse(bad, error));
  BOOST_TEST(error.find("line 1") == 0u);
  std::istringstream unknown("bogus = 1\n");
  BOOST_TEST(!t.parse(unknown, error));
}
