// alogeval: apply pMissionEval-style test criteria to a finished mission's .alog file.
#include <algorithm>
#include <fstream>
#include <iostream>
#include <ostream>
#include <string>

#include "AlogReader.h"
#include "LogicSequence.h"
#include "ToolCommandLine.h"

namespace {

constexpr std::string_view kUsage = R"(Usage:
  alogeval file.alog criteria.txt [OPTIONS]
  alogeval file.alog --testfile=criteria [OPTIONS]

Synopsis:
  Scan the given alog file and apply the test criteria of
  the given file: a sequence of tests, each made of
  lead_condition, pass_condition and fail_condition lines
  (file order groups them), as pMissionEval uses them.

Options:
  -h,--help         Displays this help message
  -v,--version      Displays the current release version
  -w,--web          Says where the full documentation is
  --testfile=FILE   The test criteria file (any suffix)
  --verbose         Report each relevant entry and the result
  -ss,--show_seq    Show the test structure before and after

Returns:
  0 Success: all tests passed
  1 All valid files, but test criteria failed
  2 Unhandled command line argument
  3 Missing alog file or could not be opened
  4 Missing criteria file or could not be opened
  5 ALog or criteria file could not be parsed (first bad
    line on stderr)
)";

constexpr ToolInfo kTool{"alogeval", kUsage};

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void printConditions(std::ostream& os, const char* label, const std::vector<LogicCondition>& cs) {
  os << label << " Conditions: ";
  if (cs.empty()) os << "(none)";
  for (size_t i = 0; i < cs.size(); ++i)
    os << (i ? ", " : "") << "(" << i + 1 << ") " << cs[i].text();
  os << "\n";
}

// The test structure and where it stands (--show_seq).
void printSequence(std::ostream& os, const LogicSequence& sequence) {
  auto yes = [](bool b) { return b ? "true" : "false"; };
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

// How many aspects are graded (they are, in order): the index --verbose reports, one past
// the failed aspect once one has failed.
size_t gradedAspects(const LogicSequence& sequence) {
  const auto& aspects = sequence.aspects();
  return static_cast<size_t>(std::count_if(
      aspects.begin(), aspects.end(),
      [](const LogicSequence::Aspect& a) { return a.grade != MissionGrade::Pending; }));
}

}  // namespace

int main(int argc, char** argv) {
  std::string in_file, test_file;
  bool verbose = false, show_seq = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (handleCommonOption(kTool, arg)) return 0;
    if (arg == "--verbose") {
      verbose = true;
    } else if (arg == "-ss" || arg == "--show_seq") {
      show_seq = true;
    } else if (optionValue(arg, "--testfile", test_file)) {
    } else if (isAlogFileName(arg) && in_file.empty()) {
      in_file = arg;
    } else if (endsWith(arg, ".txt") && test_file.empty()) {
      test_file = arg;
    } else {
      reportBadArgument(kTool, arg);
      return 2;
    }
  }
  AlogReader reader;
  if (in_file.empty() || !reader.open(in_file)) {
    std::cerr << "alogeval: " << (in_file.empty() ? "no alog file given" : reader.error()) << "\n";
    return 3;
  }
  std::ifstream criteria(test_file);
  if (test_file.empty() || !criteria) {
    std::cerr << "alogeval: cannot open criteria file " << test_file << "\n";
    return 4;
  }
  LogicSequence sequence;
  std::string error;
  if (!sequence.parse(criteria, error)) {
    std::cerr << "alogeval: " << test_file << ": " << error << "\n";
    return 5;
  }
  if (show_seq) printSequence(std::cout, sequence);

  const std::vector<std::string> vars = sequence.variables();
  LogicValueMap values;
  if (verbose) std::cout << "BEGIN ALogEvaluator: Handling ALog File:\n";
  AlogEntry entry;
  while (!sequence.evaluated() && reader.nextEntry(entry)) {
    const std::string var(entry.var);
    if (std::find(vars.begin(), vars.end(), var) == vars.end()) continue;
    const std::string value(trimmedValue(entry));
    if (double number = 0; numericValue(entry, number)) {
      values.set(var, number);
    } else {
      values.set(var, value);
    }
    sequence.update(values);
    if (verbose) {
      std::cout << "  " << entry.time << "    " << var << "  " << value << "  ["
                << (sequence.evaluated() ? "true" : "false") << ","
                << (sequence.satisfied() ? "true" : "false") << "] (" << gradedAspects(sequence)
                << ")\n";
    }
  }
  if (verbose) {
    if (sequence.evaluated()) std::cout << "EVALUATION COMPLETE\n";
    std::cout << "END  ALogEvaluator: Handling ALog File\n";
  }
  if (show_seq) printSequence(std::cout, sequence);
  if (verbose || show_seq)
    std::cout << "Result: pass=" << (sequence.satisfied() ? "true" : "false") << "\n";
  if (reportInputDamage(kTool, reader)) return 5;
  return sequence.satisfied() ? 0 : 1;
}
