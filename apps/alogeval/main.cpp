// alogeval: apply pMissionEval-style test criteria to a finished mission's .alog file.
#include <fstream>
#include <iostream>
#include <string>

#include "AlogEvaluation.h"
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
  if (show_seq) printSequenceReport(std::cout, sequence);
  evaluateAlog(reader, sequence, verbose ? &std::cout : nullptr);
  if (show_seq) printSequenceReport(std::cout, sequence);
  if (verbose || show_seq)
    std::cout << "Result: pass=" << (sequence.satisfied() ? "true" : "false") << "\n";
  if (reportInputDamage(kTool, reader)) return 5;
  return sequence.satisfied() ? 0 : 1;
}
