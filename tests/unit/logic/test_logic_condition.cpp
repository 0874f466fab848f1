#include <boost/test/unit_test.hpp>

#include "LogicCondition.h"

namespace {

LogicCondition parsed(const std::string& text) {
  auto result = LogicCondition::parse(text);
  BOOST_REQUIRE_MESSAGE(result.ok(), text + " -> " + result.error.describe());
  return *result.condition;
}

bool holds(const std::string& text, const LogicValueMap& vars) {
  return parsed(text).evaluate(vars);
}

LogicParseError errorOf(const std::string& text) {
  auto result = LogicCondition::parse(text);
  BOOST_REQUIRE_MESSAGE(!result.ok(), text + " should not parse");
  return result.error;
}

}  // namespace

// Guide ch. 22 Example 1: string matching is case-insensitive, variable names are not.
BOOST_AUTO_TEST_CASE(example1_string_relation) {
  LogicValueMap vars;
  vars.set("DEPLOY", "TRUE");
  BOOST_CHECK(holds("(DEPLOY    = true)", vars));
  BOOST_CHECK(holds("DEPLOY = true", vars));
  BOOST_CHECK(holds("DEPLOY=true", vars));
  LogicValueMap lower;
  lower.set("deploy", "true");
  BOOST_CHECK(!holds("(DEPLOY = true)", lower));
}

// Example 2: numeric relations.
BOOST_AUTO_TEST_CASE(example2_numeric_relation) {
  LogicValueMap vars;
  vars.set("QUALITY", 75.0);
  BOOST_CHECK(holds("(QUALITY >= 75)", vars));
  BOOST_CHECK(!holds("(QUALITY > 75)", vars));
  BOOST_CHECK(holds("QUALITY <= 75.0", vars));
  BOOST_CHECK(holds("QUALITY < 80", vars));
  BOOST_CHECK(holds("QUALITY = 75", vars));
  BOOST_CHECK(holds("QUALITY != 74", vars));
  // A quoted literal is a string, so a numeric variable never matches it.
  BOOST_CHECK(!holds("QUALITY = \"75\"", vars));
}

// Example 3: two variables; differing types make any relation false.
BOOST_AUTO_TEST_CASE(example3_two_variables) {
  LogicValueMap vars;
  vars.set("REQUESTED_STATE", "run");
  vars.set("RUN_STATE", 7.0);
  BOOST_CHECK(!holds("(REQUESTED_STATE != $(RUN_STATE))", vars));
  BOOST_CHECK(!holds("(REQUESTED_STATE = $(RUN_STATE))", vars));
  vars.set("RUN_STATE", "stop");
  BOOST_CHECK(holds("(REQUESTED_STATE != $(RUN_STATE))", vars));
  vars.set("RUN_STATE", "RUN");
  BOOST_CHECK(holds("(REQUESTED_STATE = $(RUN_STATE))", vars));
  vars.erase("RUN_STATE");
  BOOST_CHECK(!holds("(REQUESTED_STATE != $(RUN_STATE))", vars));
  BOOST_CHECK((parsed("(A = $(B))").getVarNames() == std::vector<std::string>{"A", "B"}));
}

// Example 4: or.
BOOST_AUTO_TEST_CASE(example4_or) {
  LogicValueMap vars;
  vars.set("DEPLOY", "false");
  vars.set("QUALITY", 80.0);
  BOOST_CHECK(holds("(DEPLOY = true) or (QUALITY >= 75)", vars));
  vars.set("QUALITY", 10.0);
  BOOST_CHECK(!holds("(DEPLOY = true) or (QUALITY >= 75)", vars));
  vars.set("DEPLOY", "true");
  BOOST_CHECK(holds("(DEPLOY = true) OR (QUALITY >= 75)", vars));
}

// Example 5: and, not (`!`), nesting; undefined and wrong-typed variables make relations false.
BOOST_AUTO_TEST_CASE(example5_nested) {
  const std::string expr = "(MSG != error) and !((K <= 10) or (w != 0))";
  LogicValueMap vars;
  vars.set("MSG", "ok");
  vars.set("K", 20.0);
  vars.set("w", 0.0);
  BOOST_CHECK(holds(expr, vars));
  vars.set("K", 5.0);
  BOOST_CHECK(!holds(expr, vars));
  vars.set("K", 20.0);
  vars.set("MSG", "Error");
  BOOST_CHECK(!holds(expr, vars));
  BOOST_CHECK((parsed(expr).getVarNames() == std::vector<std::string>{"MSG", "K", "w"}));
}

BOOST_AUTO_TEST_CASE(undefined_and_wrong_type_are_false) {
  LogicValueMap vars;
  BOOST_CHECK(!holds("(w != 0)", vars));
  BOOST_CHECK(!holds("(w = 0)", vars));
  BOOST_CHECK(holds("not (w != 0)", vars));
  vars.set("w", "alpha");
  BOOST_CHECK(!holds("(w != 0)", vars));
  BOOST_CHECK(!holds("(w = 0)", vars));
}

BOOST_AUTO_TEST_CASE(mode_relations) {
  LogicValueMap vars;
  vars.set("MODE", "ACTIVE:STATION-KEEPING");
  BOOST_CHECK(holds("MODE==STATION-KEEPING", vars));
  BOOST_CHECK(holds("(MODE == ACTIVE)", vars));
  BOOST_CHECK(!holds("MODE = ACTIVE", vars));  // single '=' is exact equality
  BOOST_CHECK(holds("MODE = active:station-keeping", vars));
  BOOST_CHECK(!holds("MODE == LOITERING", vars));
}

BOOST_AUTO_TEST_CASE(precedence_keywords_and_quotes) {
  LogicValueMap vars;
  vars.set("A", 1.0);
  vars.set("B", 2.0);
  vars.set("C", 3.0);
  vars.set("S", "hello world");
  // and binds tighter than or.
  BOOST_CHECK(holds("(A = 9) and (B = 2) or (C = 3)", vars));
  BOOST_CHECK(!holds("(A = 9) and ((B = 2) or (C = 3))", vars));
  BOOST_CHECK(holds("(A = 1) && (B = 2)", vars));
  BOOST_CHECK(holds("(A = 9) || (B = 2)", vars));
  BOOST_CHECK(holds("NOT(A = 9)", vars));
  BOOST_CHECK(holds("((A = 1))", vars));
  BOOST_CHECK(holds("S = \"Hello World\"", vars));
  BOOST_CHECK(holds("(S = hello world)", vars));
  BOOST_CHECK(holds("(S = \"a (b) = c\") or (A = 1)", vars));
  BOOST_CHECK(holds("(S > apple) and (S < zebra)", vars));
  // Keywords must stand alone: these are variables named "notice" and "order".
  vars.set("notice", 1.0);
  BOOST_CHECK(holds("notice = 1", vars));
  vars.set("order", 2.0);
  BOOST_CHECK(holds("(order = 2)", vars));
}

BOOST_AUTO_TEST_CASE(errors_point_at_the_column) {
  auto e = errorOf("(DEPLOY = true");
  BOOST_CHECK_EQUAL(e.column, 1u);
  BOOST_CHECK(e.describe().find("never closed") != std::string::npos);

  e = errorOf("(A = 1) and B = 2");
  BOOST_CHECK_EQUAL(e.column, 13u);
  BOOST_CHECK(e.message.find("parentheses") != std::string::npos);

  e = errorOf("(A 1)");
  BOOST_CHECK_EQUAL(e.column, 4u);
  BOOST_CHECK(e.message.find("expected a relation") != std::string::npos);

  e = errorOf("(A = )");
  BOOST_CHECK_EQUAL(e.column, 6u);

  e = errorOf("DEPLOY = true and RETURN = false");
  BOOST_CHECK_EQUAL(e.column, 26u);

  e = errorOf("(A = 1) (B = 2)");
  BOOST_CHECK_EQUAL(e.column, 9u);

  e = errorOf("");
  BOOST_CHECK_EQUAL(e.column, 1u);
  e = errorOf("   ");
  BOOST_CHECK_EQUAL(e.column, 4u);
  e = errorOf("= 5");
  BOOST_CHECK_EQUAL(e.column, 1u);
  e = errorOf("(A = $(B)");
  e = errorOf("(A = $( ))");
  e = errorOf("(A = \"open)");
  e = errorOf("!");
  e = errorOf("(A = 1) and");
}

BOOST_AUTO_TEST_CASE(hostile_input_never_crashes) {
  BOOST_CHECK(!LogicCondition::parse(std::string(100000, '(')).ok());
  BOOST_CHECK(!LogicCondition::parse(std::string(5000, '!')).ok());
  BOOST_CHECK(!LogicCondition::parse(")))))").ok());
  BOOST_CHECK(LogicCondition::parse("X = 1e999").ok());
  const char junk[] = {'(', 'A', '=', '\0', ')', 0};
  LogicCondition::parse(std::string(junk, 5));
}
