#include "AlogEvaluation.h"

#include <algorithm>
#include <ostream>
#include <string>
#include <vector>

namespace {

const char* yes(bool b) { return b ? "true" : "false"; }

void printConditions(std::ostream& os, const char* label, const std::vector<LogicCondition>& cs) {
  os << label << " Conditions: ";
  if (cs.empty()) os << "(none)";
  for (size_t i = 0; i < cs.size(); ++i)
    os << (i ? ", " : "") << "(" << i + 1 << ") " << cs[i].text();
  os << "\n";
}

// How many aspects are graded (they are, in order): the index --verbose reports, one past
// the failed aspect once one has failed.
size_t gradedAspects(const LogicSequence& sequence) {
  const auto& aspects = sequence.aspects();
  return static_cast<size_t>(std::count_if(
      aspects.begin(), aspects.end(),
      [](const LogicSequence::Aspect& a) { return a.grade != MissionGrade::Pending; }));
}

}  // namespace

void evaluateAlog(AlogReader& reader, LogicSequence& sequence, std::ostream* verbose) {
  const std::vector<std::string> vars = sequence.variables();
  LogicValueMap values;
  if (verbose) *verbose << "BEGIN ALogEvaluator: Handling ALog File:\n";
  AlogEntry entry;
  while (!sequence.evaluated() && reader.nextEntry(entry)) {
    const std::string var(entry.var);
    if (std::find(vars.begin(), vars.end(), var) == vars.end()) continue;
    const std::string value(trimmedValue(entry));
    if (double number = 0; numericValue(entry, number))
      values.set(var, number);
    else
      values.set(var, value);
    sequence.update(values);
    if (verbose)
      *verbose << "  " << entry.time << "    " << var << "  " << value << "  ["
               << yes(sequence.evaluated()) << "," << yes(sequence.satisfied()) << "] ("
               << gradedAspects(sequence) << ")\n";
  }
  if (verbose) {
    if (sequence.evaluated()) *verbose << "EVALUATION COMPLETE\n";
    *verbose << "END  ALogEvaluator: Handling ALog File\n";
  }
}

void printSequenceReport(std::ostream& os, const LogicSequence& sequence) {
  const auto& aspects = sequence.aspects();
  os << "BEGIN ALogEvaluator LogicTestSequence ======\n";
  os << "LogicTestSequence: Total Aspects:" << aspects.size() << "\n";
  os << "Enabled: true\nEvaluated: " << yes(sequence.evaluated())
     << "\nSatisfied: " << yes(sequence.satisfied()) << "\nStatus: " << gradeText(sequence.grade())
     << "\n";
  for (size_t i = 0; i < aspects.size(); ++i) {
    const LogicSequence::Aspect& a = aspects[i];
    os << "++++++ aspect[" << i << "] ++++++\n";
    printConditions(os, "Lead", a.lead);
    printConditions(os, "Pass", a.pass);
    printConditions(os, "Fail", a.fail);
    os << "Enabled(true), Evaluated(" << yes(a.grade != MissionGrade::Pending) << "), Satisfied("
       << yes(a.grade == MissionGrade::Pass) << "), Status(" << gradeText(a.grade) << ")\n";
  }
  os << "END ALogEvaluator LogicTestSequence ======\n";
}
