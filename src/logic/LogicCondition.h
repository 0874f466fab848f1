// A parsed logic condition (users guide ch. 22), as used in behavior `condition` lines,
// mode declarations and uTimerScript.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "LogicVariables.h"

struct LogicNode;

// Where and why a condition failed to parse. Columns count from 1 in the text given.
struct LogicParseError {
  size_t column = 0;
  std::string message;
  std::string describe() const;  // "column 12: expected ')'"
};

struct LogicParseResult;

// Immutable once parsed; copies share the expression tree, so behaviors holding
// conditions copy cheaply when they are cloned or spawned.
class LogicCondition {
 public:
  // Grammar:
  //   expression := relation | operand (("and" | "or") operand)*   -- "and" binds tighter
  //   operand    := "(" expression ")" | ("not" | "!") operand
  //   relation   := VAR op value    op := = == != < <= > >=
  //   value      := number | "quoted string" | bare-string | $(VAR)
  // Each operand of and/or must be parenthesised; a bare relation may stand alone.
  static LogicParseResult parse(const std::string& text);

  bool evaluate(const LogicVariables& vars) const;
  // Every variable the condition reads (both sides of $() relations), in order, unique.
  std::vector<std::string> getVarNames() const;
  const std::string& text() const { return m_text; }

 private:
  std::string m_text;
  std::shared_ptr<const LogicNode> m_root;
  friend class LogicParser;
};

struct LogicParseResult {
  std::optional<LogicCondition> condition;
  LogicParseError error;
  bool ok() const { return condition.has_value(); }
};
