// A node of a parsed logic expression: a relation, or and/or/not over sub-expressions.
#pragma once

#include <memory>
#include <vector>

#include "Relation.h"

struct LogicNode {
  enum class Kind { Relation, And, Or, Not };
  Kind kind = Kind::Relation;
  Relation relation;                                 // Kind::Relation only
  std::vector<std::unique_ptr<LogicNode>> children;  // two for And/Or, one for Not

  bool evaluate(const LogicVariables& vars) const;
  void addVarNames(std::vector<std::string>& names) const;
};
