// Where a logic condition looks up the current values of the variables it names.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "LogicValue.h"

// The helm's info buffer and other apps' local snapshots implement this; a condition only
// reads through it, so it never needs to know how the values arrived.
class LogicVariables {
 public:
  virtual ~LogicVariables() = default;
  // nullopt when the variable has never been given a value.
  virtual std::optional<LogicValue> lookup(const std::string& name) const = 0;
};

// A plain map of values: enough for tools with their own snapshot, and for tests.
class LogicValueMap : public LogicVariables {
 public:
  void set(const std::string& name, LogicValue value) { m_values[name] = std::move(value); }
  void erase(const std::string& name) { m_values.erase(name); }
  std::optional<LogicValue> lookup(const std::string& name) const override;

 private:
  std::map<std::string, LogicValue> m_values;
};
