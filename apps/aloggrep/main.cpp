// aloggrep: keep the .alog entries of the named variables or sources.
#include <iostream>
#include <string>

#include "AlogGrepper.h"
#include "AlogReader.h"
#include "MBUtils.h"
#include "NodeName.h"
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
  in.alog  - The input logfile (.alog or .alog.gz).
  out.alog - The newly generated output logfile. If no
             file provided, output goes to stdout. The word
             "vname" in its name becomes the log's node name.
  VAR      - The name of a MOOS variable
  SRC      - The name of a MOOS process (source)

Options:
  -h,--help         Displays this help message
  -v,--version      Displays the current release version
  -w,--web          Says where the full documentation is
  -f,--force        Overwrite an existing output file
  -q,--quiet        No header and no report
  -nr,--no_report   No report at the end
  -nc,--no_comments No header (comment) lines; they count
                    as excluded lines in the report
  -s,--sort         Sort the retained entries by time
  -d,--duplicates   Remove duplicate entries (when sorting)
  -sd               Both of the above
  -gl,--gap_len     Keep *_GAP and *_LEN variables too (they
                    are left out otherwise)
  -kb,--keep_bad    Keep lines that are no log entry
  --format=FIELDS   Print only the given columns, joined by the
                    separator: time, var, src, val (time:val...)
  --tv              Same as --format=time:val
  --tvv             Same as --format=time:var:val
  --v               Same as --format=val
  --subpat=KEY[:KEY] Print the fields KEY of values like
                    key1=val1,key2=val2 (keys in lower case)
  --kk              With --subpat, print key=value
  --csw,--csc,--cso,--css
                    Separate printed columns with a blank,
                    a comma, a colon or a semicolon
  --first           Only the first matching entry
  --final           Only the final matching entry

Returns 0 on success, 1 on a bad command line, an unreadable
input or a damaged/truncated input (first bad line on stderr).

See also: alogscan, alogrm, alogclip, alogview
)";

constexpr ToolInfo kTool{"aloggrep", kUsage};

// "--x" and "-x" both name the option x.
bool isOption(const std::string& arg, std::string_view name) {
  return arg == std::string("-") + std::string(name) ||
         arg == std::string("--") + std::string(name);
}

}  // namespace

int main(int argc, char** argv) {
  GrepOptions options;
  std::string in_file, out_file, format, subpattern;
  bool force = false, report = true;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (handleCommonOption(kTool, arg)) return 0;
    if (arg == "-s" || arg == "--sort") {
      options.sort = true;
    } else if (arg == "-d" || arg == "--duplicates") {
      options.remove_duplicates = true;
    } else if (arg == "-sd" || arg == "-ds") {
      options.sort = options.remove_duplicates = true;
    } else if (arg == "-q" || arg == "--quiet") {
      report = false;
      options.header = false;
    } else if (arg == "-nr" || arg == "--no_report") {
      report = false;
    } else if (arg == "-nc" || arg == "--no_comments") {
      options.header = false;
      options.count_comments = true;
    } else if (arg == "-gl" || arg == "--gap_len") {
      options.gap_lines = true;
    } else if (arg == "-kb" || arg == "--keep_bad") {
      options.keep_bad = true;
    } else if (arg == "-f" || arg == "--force") {
      force = true;
    } else if (isOption(arg, "tv")) {
      format = "time:val";
    } else if (isOption(arg, "tvv")) {
      format = "time:var:val";
    } else if (isOption(arg, "v") && arg != "-v") {
      format = "val";
    } else if (optionValue(arg, "--format", format)) {
    } else if (optionValue(arg, "--subpat", subpattern)) {
      options.subpattern = parseString(subpattern, ':');
    } else if (isOption(arg, "kk")) {
      options.keep_keys = true;
    } else if (isOption(arg, "csw")) {
      options.separator = ' ';
    } else if (isOption(arg, "csc")) {
      options.separator = ',';
    } else if (isOption(arg, "cso")) {
      options.separator = ':';
    } else if (isOption(arg, "css")) {
      options.separator = ';';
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
  // A file to write always gets its header, so it stays a valid .alog.
  if (!out_file.empty()) options.header = true;
  AlogReader reader;
  if (!openInput(kTool, in_file, reader)) return 1;
  if (out_file.find("vname") != std::string::npos) {
    AlogReader scan;
    if (!openInput(kTool, in_file, scan)) return 1;
    const std::string vname = findNodeName(scan).value_or("");
    std::cout << "vname_discovered:[" << vname << "]\n";
    out_file = findReplace(out_file, "vname", vname);
  }
  OutputBuffer out;
  if (!openOutput(kTool, out_file, force, out)) return 1;
  // Sorting streams in two passes, each with its own reader.
  AlogReader second_pass;
  if (options.sort && !openInput(kTool, in_file, second_pass)) return 1;
  AlogGrepper grepper(options);
  grepper.run(reader, out, options.sort ? &second_pass : nullptr);
  const bool single_values = !options.columns.empty() || options.pick != GrepPick::All;
  if (report && !single_values) {
    out.flush();  // the report follows the lines when both go to stdout
    printFilterReport(std::cout, grepper.tally(), options.sort);
  }
  if (!closeOutput(kTool, out)) return 1;
  return reportInputDamage(kTool, reader) ? 1 : 0;
}
