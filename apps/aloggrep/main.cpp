// aloggrep: keep the .alog entries of the named variables or sources.
#include <iostream>
#include <string>

#include "AlogGrepper.h"
#include "AlogReader.h"
#include "OutputBuffer.h"
#include "ToolCommandLine.h"

namespace {

constexpr std::string_view kUsage = R"(Usage:
  aloggrep in.alog [VAR] [SRC] [out.alog] [OPTIONS]

Synopsis:
  Create a new MOOS .alog file by retaining only the
  given MOOS variables or sources from a given .alog file.
  Only the variable (2nd) and source (3rd) columns are matched.
  A trailing '*' matches any suffix: NAV_* matches NAV_X.

Standard Arguments:
  in.alog  - The input logfile.
  out.alog - The newly generated output logfile. If no
             file provided, output goes to stdout.
  VAR      - The name of a MOOS variable
  SRC      - The name of a MOOS process (source)

Options:
  -h,--help         Displays this help message
  -v,--version      Displays the current release version
  -w,--web          Says where the full documentation is
  -f,--force        Overwrite an existing output file
  -q,--quiet,--no_report
                    Suppress the report at the end
  -s,--sort         Sort the retained entries by time
  -d,--duplicates   Remove duplicate entries
  -sd               Both of the above
  --format=FIELDS   Print only the given columns, joined by the
                    separator: time, var, src, val (time:val...)
  --tv              Same as --format=time:val
  --v               Same as --format=val
  --subpat=FIELD    Print the value of FIELD from values like
                    FIELD1=VAL1,FIELD2=VAL2
  --cso             Separate printed columns with a colon
  --csc             Separate printed columns with a comma
  --first           Only the first matching entry
  --final           Only the final matching entry

Returns 0 on success, 1 on a bad command line, an unreadable
input or a damaged/truncated input (first bad line on stderr).

See also: alogscan, alogrm, alogclip, alogview
)";

constexpr ToolInfo kTool{"aloggrep", kUsage};

}  // namespace

int main(int argc, char** argv) {
  GrepOptions options;
  std::string in_file, out_file, format;
  bool force = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (handleCommonOption(kTool, arg)) return 0;
    if (arg == "-s" || arg == "--sort") {
      options.sort = true;
    } else if (arg == "-d" || arg == "--duplicates") {
      options.remove_duplicates = true;
    } else if (arg == "-sd" || arg == "-ds") {
      options.sort = options.remove_duplicates = true;
    } else if (arg == "-q" || arg == "--quiet" || arg == "--no_report") {
      options.report = false;
    } else if (arg == "-f" || arg == "--force") {
      force = true;
    } else if (arg == "--tv") {
      format = "time:val";
    } else if (arg == "--v") {
      format = "val";
    } else if (optionValue(arg, "--format", format)) {
    } else if (optionValue(arg, "--subpat", options.subpattern)) {
    } else if (arg == "--cso") {
      options.separator = ':';
    } else if (arg == "--csc") {
      options.separator = ',';
    } else if (arg == "--first") {
      options.pick = GrepPick::First;
    } else if (arg == "--final") {
      options.pick = GrepPick::Final;
    } else if (takeAlogFiles(arg, in_file, out_file)) {
    } else if (!arg.empty() && arg[0] != '-') {
      options.patterns.add(arg);
    } else {
      reportBadArgument(kTool, arg);
      return 1;
    }
  }
  if (!format.empty() && !parseGrepColumns(format, options.columns)) {
    std::cerr << "aloggrep: unknown --format " << format << " (fields: time, var, src, val)\n";
    return 1;
  }
  // Data for plotting has no use for the re-sent copies pLogger logs; the original drops
  // them in this mode too.
  if (!options.columns.empty()) options.remove_duplicates = true;
  AlogReader reader;
  if (!openInput(kTool, in_file, reader)) return 1;
  OutputBuffer out;
  if (!openOutput(kTool, out_file, force, out)) return 1;
  // Sorting streams in two passes, each with its own reader.
  AlogReader second_pass;
  if (options.sort && !openInput(kTool, in_file, second_pass)) return 1;
  AlogGrepper grepper(options);
  grepper.run(reader, out, options.sort ? &second_pass : nullptr);
  const bool single_values = !options.columns.empty() || options.pick != GrepPick::All;
  if (options.report && !single_values) {
    out.flush();  // the report follows the lines when both go to stdout
    printFilterReport(std::cout, grepper.tally(), options.sort);
  }
  if (!closeOutput(kTool, out)) return 1;
  return reportInputDamage(kTool, reader) ? 1 : 0;
}
