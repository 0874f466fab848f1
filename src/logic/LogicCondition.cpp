#include "LogicCondition.h"

#include <algorithm>

#include "LogicNode.h"
#include "LogicParser.h"

std::string LogicParseError::describe() const {
  return "column " + std::to_string(column) + ": " + message;
}

LogicParseResult LogicCondition::parse(const std::string& text) {
  return LogicParser(text).parse();
}

bool LogicCondition::evaluate(const LogicVariables& vars) const {
  return m_root && m_root->evaluate(vars);
}

std::vector<std::string> LogicCondition::getVarNames() const {
  std::vector<std::string> all;
  if (m_root) m_root->addVarNames(all);
  std::vector<std::string> unique;
  for (const auto& name : all)
    if (std::find(unique.begin(), unique.end(), name) == unique.end()) unique.push_back(name);
  return unique;
}
