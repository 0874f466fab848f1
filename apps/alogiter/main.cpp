// alogiter: how well each app kept its iterate rate, from its ITER_GAP/ITER_LEN posts.
#include <iostream>
#include <string>

#include "AlogReader.h"
#include "IterGapAnalyzer.h"
#include "ToolCommandLine.h"

namespace {

constexpr std::string_view kUsage = R"(Usage:
  alogiter in.alog [OPTIONS]

Synopsis:
  Analyze the ITER_GAP and ITER_LEN information provided by
  all applications recorded in the given alog file.

Standard Arguments:
  file.alog - The input logfile.

Options:
  -h,--help      Displays this help message
  -v,--version   Displays the current release version

Further Notes:
  Returns 0 on success, 1 on a bad command line, an unreadable
  input or a damaged/truncated input (first bad line on stderr).
  See also: alogscan, alogrm, alogclip, alogview, aloggrep
)";

constexpr ToolInfo kTool{"alogiter", kUsage};

}  // namespace

int main(int argc, char** argv) {
  std::string in_file;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (handleCommonOption(kTool, arg)) return 0;
    if (isAlogFileName(arg) && in_file.empty()) {
      in_file = arg;
    } else {
      reportBadArgument(kTool, arg);
      return 1;
    }
  }
  AlogReader reader;
  if (!openInput(kTool, in_file, reader)) return 1;
  std::cout << "Processing on file : " << in_file << "\n";
  IterGapAnalyzer analyzer;
  AlogEntry entry;
  while (reader.nextEntry(entry)) analyzer.add(entry);
  analyzer.print(std::cout);
  return reportInputDamage(kTool, reader) ? 1 : 0;
}
