// A mission's logic test (guide ch. 67.3.3), as pMissionEval applies it live and alogeval
// applies it to a finished log: aspects in configuration (or file) order, each with lead,
// pass and fail conditions. One aspect is addressed at a time; once all its lead conditions
// hold it passes if every pass condition holds and no fail condition does, and the next
// aspect is addressed. A failed aspect fails the sequence at once (the mission cannot pass
// any more); all aspects passed passes it.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "LogicCondition.h"
#include "LogicVariables.h"

enum class MissionGrade { Pending, Pass, Fail };
const char* gradeText(MissionGrade grade);  // "pending", "pass", "fail"

enum class ConditionKind { Lead, Pass, Fail };

class LogicSequence {
 public:
  struct Aspect {
    std::vector<LogicCondition> lead, pass, fail;
    MissionGrade grade = MissionGrade::Pending;
  };

  // In configuration order: a lead condition that follows a pass or fail condition opens
  // a new aspect.
  void add(ConditionKind kind, const LogicCondition& condition);
  // Starts over with the conditions of a criteria file (alogeval's): "lead_condition = ...",
  // "pass_condition = ...", "fail_condition = ..." lines added in file order; blank lines
  // and "//" comments are skipped. False with `error` ("line 3: column 7: expected ...") on
  // anything else, or "no conditions found".
  bool parse(std::istream& in, std::string& error);

  bool empty() const { return aspects_.empty(); }
  const std::vector<Aspect>& aspects() const { return aspects_; }
  // Every variable the conditions read, in order, unique.
  std::vector<std::string> variables() const;

  // Re-evaluates against the current values. One instant may settle several aspects in a
  // row (their leads may all hold at once). Returns true when this call settled the grade.
  bool update(const LogicVariables& values);

  MissionGrade grade() const { return grade_; }
  bool evaluated() const { return grade_ != MissionGrade::Pending; }
  bool satisfied() const { return grade_ == MissionGrade::Pass; }
  // The aspect being addressed; after a failure, the one that failed.
  size_t currentIndex() const { return index_; }
  // "pass", "fail", "current" (being addressed) or "pending" (not reached).
  std::string aspectStatus(size_t index) const;
  // One line on where the check stands, posted as MISSION_LCHECK_STAT:
  // "unmet_lead_cond: [ARRIVED=true]", "pass", "fail: aspect 1: unmet_pass_cond: [..]" or
  // "fail: aspect 0: met_fail_cond: [..]".
  const std::string& checkStatus() const { return status_; }

 private:
  std::vector<Aspect> aspects_;
  bool last_was_lead_ = false;
  size_t index_ = 0;
  MissionGrade grade_ = MissionGrade::Pending;
  std::string status_ = "no_conditions";
};
