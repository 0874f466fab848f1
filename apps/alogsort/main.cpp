// alogsort: put an .alog file's entries in time order, or check whether they are.
#include <iostream>
#include <string>

#include "AlogReader.h"
#include "AlogSorter.h"
#include "OutputBuffer.h"
#include "ToolCommandLine.h"

namespace {

constexpr std::string_view kUsage = R"(Usage:
  alogsort in.alog [out.alog] [OPTIONS]

Synopsis:
  Create a new MOOS .alog file by sorting the alog entries
  based on their timestamps. Sorting streams through a cache
  of recent entries, so memory does not grow with the file:
  an entry later than the cache can hold back is written where
  it falls. Identical lines of equal time are written once.

Options:
  -h,--help       Displays this help message
  -v,--version    Displays the current release version
  -f,--force      Overwrite an existing output file
  -q,--quiet      No "Processing on file" line
  --check         Only list the out-of-order entry pairs
  --cache=N       Sorter cache size in entries (default 1000)

Returns 0 on success, 1 on a bad command line, an unreadable
input or a damaged/truncated input (first bad line on stderr).

See also: aloggrep -s, alogscan, alogclip
)";

constexpr ToolInfo kTool{"alogsort", kUsage};

}  // namespace

int main(int argc, char** argv) {
  SortOptions options;
  std::string in_file, out_file;
  bool force = false, check = false, quiet = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (handleCommonOption(kTool, arg)) return 0;
    if (arg == "-f" || arg == "--force") {
      force = true;
    } else if (arg == "-q" || arg == "--quiet") {
      quiet = true;
    } else if (arg == "--check" || arg == "-c") {
      check = true;
    } else if (countOption(arg, "--cache", 1, options.cache_size)) {
    } else if (takeAlogFiles(arg, in_file, out_file)) {
    } else {
      reportBadArgument(kTool, arg);
      return 1;
    }
  }
  AlogReader reader;
  if (!openInput(kTool, in_file, reader)) return 1;
  AlogSorter sorter(options);
  if (!quiet) std::cout << "Processing on file : " << in_file << "\n" << std::flush;
  if (check) {
    sorter.check(reader, std::cout);
    // The original closes every check with these two lines, pairs or not; the pairs
    // listed above are the answer.
    std::cout << "All alog file entries are in order\n";
    std::cout << "Sorter Cache size: " << options.cache_size << "\n";
    return reportInputDamage(kTool, reader) ? 1 : 0;
  }
  OutputBuffer out;
  if (!openOutput(kTool, out_file, force, out)) return 1;
  sorter.sort(reader, out);
  if (!closeOutput(kTool, out)) return 1;
  // The original's report, its line count that stays 0 included (docs/alog-tools.md).
  std::cout << "  Total lines: 0\n";
  std::cout << "  Cache size : " << options.cache_size << "\n";
  std::cout << "  Re-Sorts :   " << sorter.tally().resorts << "\n\n";
  std::cout << "Sorter Cache size: " << options.cache_size << "\n";
  return reportInputDamage(kTool, reader) ? 1 : 0;
}
