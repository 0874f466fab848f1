// The helm's snapshot of the MOOSDB: what every behavior reads during an iteration.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "LogicVariables.h"

// Holds the latest value of each variable (string or double) with the buffer time it
// arrived, plus every value received since the last iteration (clearDeltaVectors()), so a
// behavior can see all changes, not just the last. Times are the helm's local clock:
// seconds since the helm launched, set once per iteration so every behavior agrees.
class InfoBuffer : public LogicVariables {
 public:
  void setCurrTime(double t) { m_curr_time = t; }
  double getCurrTime() const { return m_curr_time; }

  // A variable holds one type at a time; setting the other type replaces it.
  void setValue(const std::string& var, double value);
  void setValue(const std::string& var, const std::string& value);
  void clearDeltaVectors();

  bool isKnown(const std::string& var) const { return m_entries.count(var) > 0; }
  // `ok` is false when the variable is unknown or holds the other type.
  double dQuery(const std::string& var, bool& ok) const;
  std::string sQuery(const std::string& var, bool& ok) const;
  // Seconds since the variable was last set (0 when set at this iteration's time), -1 if
  // unknown.
  double tQuery(const std::string& var) const;
  // Values set since clearDeltaVectors(), oldest first; empty when none.
  std::vector<double> dQueryDeltas(const std::string& var, bool& ok) const;
  std::vector<std::string> sQueryDeltas(const std::string& var, bool& ok) const;

  std::optional<LogicValue> lookup(const std::string& var) const override;
  size_t size() const { return m_entries.size(); }

 private:
  struct Entry {
    bool is_string = false;
    double dval = 0;
    std::string sval;
    double time = 0;
    std::vector<double> ddeltas;
    std::vector<std::string> sdeltas;
  };
  std::map<std::string, Entry> m_entries;
  double m_curr_time = 0;
};
