// The test criteria alogeval applies to a log, as pMissionEval does live: a sequence of
// aspects, each with lead, pass and fail conditions. The sequence addresses one aspect at
// a time: once all its lead conditions hold, it passes if every pass condition holds and
// no fail condition does; then the next aspect is addressed. One failed aspect fails the
// sequence; all passed completes it.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "LogicCondition.h"
#include "LogicVariables.h"

enum class TestStatus { Pending, Pass, Fail };

class LogicTestSequence {
 public:
  // Reads "lead_condition = ...", "pass_condition = ...", "fail_condition = ..." lines in
  // file order; a lead condition after a pass or fail condition starts a new aspect.
  // False with `error` ("line 3: column 7: expected ...") on anything else.
  bool parse(std::istream& in, std::string& error);

  // Every variable the conditions read.
  std::vector<std::string> variables() const;
  // Re-evaluates against the current values; call after each relevant update.
  void update(const LogicVariables& values);

  bool evaluated() const { return status_ != TestStatus::Pending; }
  bool satisfied() const { return status_ == TestStatus::Pass; }
  TestStatus status() const { return status_; }
  size_t currentIndex() const { return index_; }
  void print(std::ostream& os) const;

 private:
  struct Aspect {
    std::vector<LogicCondition> lead, pass, fail;
    TestStatus status = TestStatus::Pending;
  };
  std::vector<Aspect> aspects_;
  size_t index_ = 0;
  TestStatus status_ = TestStatus::Pending;
};
