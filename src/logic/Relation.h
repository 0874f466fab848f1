// One relational expression of a logic condition: VAR <op> literal, or VAR <op> $(VAR2).
#pragma once

#include <string>
#include <vector>

#include "LogicValue.h"
#include "LogicVariables.h"

enum class RelationOp { Equal, ModeMatch, NotEqual, Less, LessEqual, Greater, GreaterEqual };

std::string relationOpText(RelationOp op);

struct Relation {
  std::string var;
  RelationOp op = RelationOp::Equal;
  LogicValue literal;
  // Non-empty for the $(VAR2) form: the right-hand side is that variable's current value.
  std::string rhs_var;

  // False when either side is undefined or the two sides differ in type, whatever the
  // relation: the guide makes even `!=` false in those cases. Strings compare
  // case-insensitively; `==` on strings is mode matching (ModeMatch.h).
  bool evaluate(const LogicVariables& vars) const;
  void addVarNames(std::vector<std::string>& names) const;
};
