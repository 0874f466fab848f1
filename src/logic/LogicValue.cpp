#include "LogicValue.h"

const std::string& LogicValue::string() const {
  static const std::string empty;
  const auto* text = std::get_if<std::string>(&m_value);
  return text ? *text : empty;
}
