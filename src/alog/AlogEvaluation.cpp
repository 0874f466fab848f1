#include "AlogEvaluation.h"

#include <algorithm>
#include <ostream>
#include <string>
#include <vector>

#include "MBUtils.h"
#include "TextPadding.h"

namespace {

const char* yes(bool b) { return b ? "true" : "false"; }

// "(1)  DEPLOY = true": the original sets each fail condition one blank further right.
void printConditions(std::ostream& os, const char* label, const std::vector<LogicCondition>& cs,
                     const char* indent) {
  os << label << " Conditions: ";
  if (cs.empty()) os << "(none)";
  if (!cs.empty()) os << "(" << cs.size() << ")";
  for (const LogicCondition& c : cs) os << indent << c.text();
  os << "\n";
}

// The original's status words: "pending", "pass", or why the sequence failed
// ("unmet_pass_cond: [RETURN = true]").
std::string failReason(const LogicSequence& sequence) {
  const std::string& status = sequence.checkStatus();
  const size_t at = status.find(": ", status.find("aspect "));
  return at == std::string::npos ? status : status.substr(at + 2);
}

std::string aspectStatus(const LogicSequence& sequence, size_t index) {
  const MissionGrade grade = sequence.aspects()[index].grade;
  return grade == MissionGrade::Fail ? failReason(sequence) : gradeText(grade);
}

}  // namespace

void evaluateAlog(AlogReader& reader, LogicSequence& sequence, std::ostream* verbose) {
  const std::vector<std::string> vars = sequence.variables();
  LogicValueMap values;
  if (verbose) *verbose << "BEGIN ALogEvaluator: Handling ALog File:\n";
  AlogEntry entry;
  std::string previous_time;
  bool have_previous = false;
  while (!sequence.evaluated() && reader.nextEntry(entry)) {
    const std::string var(entry.var);
    if (std::find(vars.begin(), vars.end(), var) == vars.end()) continue;
    // As aloggrep's data modes do, the original takes an entry stamped with the same time as
    // the one before it for a copy and skips it.
    const bool repeat = have_previous && previous_time == entry.time;
    previous_time.assign(entry.time);
    have_previous = true;
    if (repeat) continue;
    std::string value(trimmedValue(entry));
    if (double number = 0; numericValue(entry, number)) {
      values.set(var, number);
      value = doubleToStringX(number, 5);
    } else {
      values.set(var, value);
    }
    sequence.update(values);
    if (verbose) {
      const std::string state =
          "[" + std::string(yes(sequence.evaluated())) + "," + yes(sequence.satisfied()) + "]";
      *verbose << padLeft(entry.time, 12) << "  " << padLeft(var, 9) << "  " << value << "   "
               << padRight(state, 13) << " (" << sequence.currentIndex() << ")\n";
    }
  }
  if (verbose) {
    if (sequence.evaluated()) *verbose << "EVALUATION COMPLETE\n";
    *verbose << "END  ALogEvaluator: Handling ALog File\n";
  }
}

void printSequenceReport(std::ostream& os, const LogicSequence& sequence) {
  const auto& aspects = sequence.aspects();
  const std::string status =
      sequence.grade() == MissionGrade::Fail ? failReason(sequence) : gradeText(sequence.grade());
  os << "BEGIN ALogEvaluator LogicTestSequence ========= \n";
  os << "LogicTestSequence: Total Aspects:" << aspects.size() << "\n";
  os << "Enabled:   true\nEvaluated: " << yes(sequence.evaluated())
     << "\nSatisfied: " << yes(sequence.satisfied()) << "\nStatus:    " << status << "\n";
  for (size_t i = 0; i < aspects.size(); ++i) {
    const LogicSequence::Aspect& a = aspects[i];
    os << "++++++++++ aspect[" << i << "] +++++++++++++\n";
    printConditions(os, "Lead", a.lead, "  ");
    printConditions(os, "Pass", a.pass, "  ");
    printConditions(os, "Fail", a.fail, "   ");
    os << "Enabled(true), Evaluated(" << yes(a.grade != MissionGrade::Pending) << "), Satisfied("
       << yes(a.grade == MissionGrade::Pass) << "), Status(" << aspectStatus(sequence, i) << ")\n";
  }
  os << "END   ALogEvaluator LogicTestSequence ========= \n";
}
