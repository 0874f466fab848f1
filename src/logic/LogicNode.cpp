#include "LogicNode.h"

bool LogicNode::evaluate(const LogicVariables& vars) const {
  switch (kind) {
    case Kind::Relation:
      return relation.evaluate(vars);
    case Kind::And:
      return children[0]->evaluate(vars) && children[1]->evaluate(vars);
    case Kind::Or:
      return children[0]->evaluate(vars) || children[1]->evaluate(vars);
    case Kind::Not:
      return !children[0]->evaluate(vars);
  }
  return false;
}

void LogicNode::addVarNames(std::vector<std::string>& names) const {
  if (kind == Kind::Relation) relation.addVarNames(names);
  for (const auto& child : children) child->addVarNames(names);
}
