// alogrm: remove the .alog entries of the named variables or sources.
#include <iostream>
#include <string>

#include "AlogReader.h"
#include "AlogRemover.h"
#include "OutputBuffer.h"
#include "ToolCommandLine.h"

namespace {

constexpr std::string_view kUsage = R"(Usage:
  alogrm in.alog [VAR] [SRC] [out.alog] [OPTIONS]

Synopsis:
  Remove the entries matching the given MOOS variables or sources
  from the given .alog file and generate a new .alog file.

Standard Arguments:
  in.alog  - The input logfile.
  out.alog - The newly generated output logfile. If no
             file provided, output goes to stdout.
  VAR      - The name of a MOOS variable
  SRC      - The name of a MOOS process (source)

Options:
  -h,--help    Displays this help message
  -v,--version Displays the current release version
  -f,--force   Force overwrite of existing file
  -q,--quiet   Verbose report suppressed at conclusion
  --nostr      Remove lines with string data values
  --nonum      Remove lines with double data values
  --clean      Remove lines that have a timestamp that is
               non-numerical (or negative) or lines w/ no
               4th column

Further Notes:
  (1) The second alog is the output file. Otherwise the
      order of arguments is irrelevant.
  (2) VAR* matches any MOOS variable starting with VAR
  (3) Returns 0 on success, 1 on a bad command line, an
      unreadable input or a damaged/truncated input (first
      bad line on stderr; not with --clean, which removes
      such lines on purpose).
  (4) See also: alogscan, aloggrep, alogclip, alogview
)";

constexpr ToolInfo kTool{"alogrm", kUsage};

}  // namespace

int main(int argc, char** argv) {
  RemoveOptions options;
  std::string in_file, out_file;
  bool force = false, quiet = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (handleCommonOption(kTool, arg)) return 0;
    if (arg == "-f" || arg == "--force") {
      force = true;
    } else if (arg == "-q" || arg == "--quiet") {
      quiet = true;
    } else if (arg == "--nostr") {
      options.strings = true;
    } else if (arg == "--nonum") {
      options.numbers = true;
    } else if (arg == "--clean") {
      options.clean = true;
    } else if (takeAlogFiles(arg, in_file, out_file)) {
    } else if (!arg.empty() && arg[0] != '-') {
      options.patterns.add(arg);
    } else {
      reportBadArgument(kTool, arg);
      return 1;
    }
  }
  AlogReader reader;
  if (!openInput(kTool, in_file, reader)) return 1;
  OutputBuffer out;
  if (!openOutput(kTool, out_file, force, out)) return 1;
  const bool clean = options.clean;
  AlogRemover remover(std::move(options));
  remover.run(reader, out);
  if (!closeOutput(kTool, out)) return 1;
  // The report goes with a new file only: on stdout it would corrupt the log.
  if (!quiet && !out_file.empty()) {
    printFilterReport(std::cout, remover.tally(), false, DroppedWord::Deleted);
  }
  if (clean && !reader.readFailed()) return 0;
  return reportInputDamage(kTool, reader) ? 1 : 0;
}
