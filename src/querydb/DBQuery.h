// What uQueryDB asks a running mission (docs/uquerydb.md): logic conditions (src/logic) that
// must all hold (pass conditions) or must not (fail conditions), evaluated over the values the
// MOOSDB holds, plus variables only shown (check vars). Fed the mail of the variables it
// names; says pass, fail, or not yet, and renders the report in the original's layout.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "LogicCondition.h"
#include "LogicVariables.h"

class DBQuery {
 public:
  // False, with `why`, if the condition does not parse.
  bool addPassCondition(const std::string& text, std::string& why);
  bool addFailCondition(const std::string& text, std::string& why);
  void addCheckVar(const std::string& var);

  // Every variable to subscribe to: those of the conditions, then the check vars; unique.
  std::vector<std::string> variables() const;
  void onValue(const std::string& var, LogicValue value);

  enum class Verdict { Pass, Fail, NotYet };
  struct Result {
    Verdict verdict = Verdict::NotYet;
    // "pass", or "fail: <the first condition at fault, as written>"
    std::string text;
  };
  // A fail condition that holds fails; else all pass conditions holding passes; else the
  // first pass condition that does not hold is named and the answer is not yet (a query
  // with nothing to check passes).
  Result evaluate() const;

  size_t passConditions() const { return pass_.size(); }
  size_t failConditions() const { return fail_.size(); }

  struct ReportState {
    std::string host;
    int port = 0;
    std::optional<double> max_time;  // seconds; none: wait as long as it takes
    double start_time = 0;           // MOOS time at start-up
    double now = 0;
    int exit_value = -1;  // -1 until decided
  };
  // The appcast body, as the original's uQueryDB writes it.
  std::string report(const ReportState& state) const;

 private:
  std::vector<std::string> namesOf(const std::vector<LogicCondition>& conditions) const;
  std::string bufferText(const std::vector<std::string>& vars) const;

  std::vector<LogicCondition> pass_;
  std::vector<LogicCondition> fail_;
  std::vector<std::string> check_vars_;
  LogicValueMap values_;
  std::map<std::string, std::string> shown_;  // var -> value as text, for the report
};
