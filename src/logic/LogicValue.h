// A MOOS variable's value as logic conditions see it: a number or a string, never both.
#pragma once

#include <string>
#include <variant>

class LogicValue {
 public:
  LogicValue() = default;
  LogicValue(double number) : m_value(number) {}
  LogicValue(std::string text) : m_value(std::move(text)) {}
  LogicValue(const char* text) : m_value(std::string(text)) {}

  bool isNumber() const { return std::holds_alternative<double>(m_value); }
  bool isString() const { return !isNumber(); }
  double number() const { return isNumber() ? std::get<double>(m_value) : 0.0; }
  const std::string& string() const;

 private:
  std::variant<std::string, double> m_value;
};
