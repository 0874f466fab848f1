// alogclip: keep the .alog entries inside a time window.
#include <iostream>
#include <string>
#include <vector>

#include "AlogClipper.h"
#include "AlogNumber.h"
#include "AlogReader.h"
#include "OutputBuffer.h"
#include "ToolCommandLine.h"

namespace {

constexpr std::string_view kUsage = R"(Usage:
  alogclip in.alog mintime maxtime [out.alog] [OPTIONS]

Synopsis:
  Create a new MOOS .alog file from a given .alog file
  by removing entries outside a given time window.

Standard Arguments:
  in.alog  - The input logfile.
  mintime  - Log entries with timestamps below mintime
             will be excluded from the output file.
  maxtime  - Log entries with timestamps above maxtime
             will be excluded from the output file.
  out.alog - The newly generated output logfile. If no
             file provided, output goes to stdout.

Options:
  -h,--help      Display this usage/help message.
  -v,--version   Display version information.
  -f,--force     Overwrite an existing output file
  --verbose      Report what was clipped at conclusion.
  -b,--batch     Name the output after the input:
                 in.alog -> in_<suffix>.alog
  --suffix=S     The batch suffix (default "clip")

Further Notes:
  (1) The order of arguments may vary. The first alog
      file is treated as the input file, and the first
      numerical value is treated as the mintime.
  (2) Two numerical values, in order, must be given.
  (3) Returns 0 on success, 1 on a bad command line, an
      unreadable input or a damaged/truncated input (first
      bad line on stderr).
  (4) See also: alogscan, alogrm, aloggrep, alogview
)";

constexpr ToolInfo kTool{"alogclip", kUsage};

}  // namespace

int main(int argc, char** argv) {
  std::string in_file, out_file, suffix = "clip";
  std::vector<double> times;
  double time = 0;
  bool force = false, verbose = false, batch = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (handleCommonOption(kTool, arg)) return 0;
    if (arg == "-f" || arg == "--force") {
      force = true;
    } else if (arg == "--verbose") {
      verbose = true;
    } else if (arg == "-b" || arg == "--batch") {
      batch = true;
    } else if (optionValue(arg, "--suffix", suffix)) {
    } else if (times.size() < 2 && parseAlogNumber(arg, time)) {
      times.push_back(time);
    } else if (takeAlogFiles(arg, in_file, out_file)) {
    } else {
      // The original's words, on stdout.
      std::cout << "Unhandled argument: " << arg << "\n";
      return 1;
    }
  }
  if (in_file.empty() || times.size() != 2) {
    std::cerr << "alogclip: needs an input .alog file, a mintime and a maxtime (see alogclip "
                 "--help)\n";
    return 1;
  }
  if (batch) out_file = alogStem(in_file) + "_" + suffix + ".alog";
  AlogReader reader;
  if (!openInput(kTool, in_file, reader)) return 1;
  OutputBuffer out;
  if (!openOutput(kTool, out_file, force || batch, out)) return 1;
  AlogClipper clipper(TimeWindow{times[0], times[1]});
  clipper.run(reader, out);
  if (!closeOutput(kTool, out)) return 1;
  // With the log on stdout the report would corrupt it; it is given only for a file.
  if (verbose && !out_file.empty()) printClipReport(std::cout, in_file, clipper.tally());
  return reportInputDamage(kTool, reader) ? 1 : 0;
}
