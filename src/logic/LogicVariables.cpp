#include "LogicVariables.h"

std::optional<LogicValue> LogicValueMap::lookup(const std::string& name) const {
  auto it = m_values.find(name);
  if (it == m_values.end()) return std::nullopt;
  return it->second;
}
