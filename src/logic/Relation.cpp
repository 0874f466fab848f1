#include "Relation.h"

#include "MBUtils.h"
#include "ModeMatch.h"

std::string relationOpText(RelationOp op) {
  switch (op) {
    case RelationOp::Equal:
      return "=";
    case RelationOp::ModeMatch:
      return "==";
    case RelationOp::NotEqual:
      return "!=";
    case RelationOp::Less:
      return "<";
    case RelationOp::LessEqual:
      return "<=";
    case RelationOp::Greater:
      return ">";
    case RelationOp::GreaterEqual:
      return ">=";
  }
  return "?";
}

namespace {

template <typename T>
bool compare(RelationOp op, const T& a, const T& b) {
  switch (op) {
    case RelationOp::Equal:
    case RelationOp::ModeMatch:
      return a == b;
    case RelationOp::NotEqual:
      return a != b;
    case RelationOp::Less:
      return a < b;
    case RelationOp::LessEqual:
      return a <= b;
    case RelationOp::Greater:
      return a > b;
    case RelationOp::GreaterEqual:
      return a >= b;
  }
  return false;
}

}  // namespace

bool Relation::evaluate(const LogicVariables& vars) const {
  const auto lhs = vars.lookup(var);
  if (!lhs) return false;
  std::optional<LogicValue> rhs = literal;
  if (!rhs_var.empty()) rhs = vars.lookup(rhs_var);
  if (!rhs || lhs->isNumber() != rhs->isNumber()) return false;
  if (lhs->isNumber()) return compare(op, lhs->number(), rhs->number());
  if (op == RelationOp::ModeMatch) return modeMatch(lhs->string(), rhs->string());
  return compare(op, tolower(lhs->string()), tolower(rhs->string()));
}

void Relation::addVarNames(std::vector<std::string>& names) const {
  names.push_back(var);
  if (!rhs_var.empty()) names.push_back(rhs_var);
}
