// alogscan: per-variable statistics of an .alog file.
#include <iostream>
#include <string>

#include "AlogReader.h"
#include "AlogScanner.h"
#include "ScanReport.h"
#include "ToolCommandLine.h"

namespace {

constexpr std::string_view kUsage = R"(Usage:
  alogscan file.alog [OPTIONS]

Synopsis:
  Generate a report on the contents of a given
  MOOS .alog file.

Options:
  --sort=type   Sort by one of SIX criteria:
     start: sort by first post of a var
     stop:  sort by last post of a var
     vars:  sort by variable name
     proc:  (Default) sort by process/source name
     chars: sort by total chars for a var
     lines: sort by total lines for a var

  -l,--lines    Same as --sort=lines
  --appstat     Output application statistics
  -r,--reverse  Reverse the sorting output
  -n,--nocolors Turn off process/source color coding
  -h,--help     Displays this help message
  -v,--version  Displays the current release version
  --rate_only   Only report the data rate
  --noaux       Ignore auxilliary source info

Returns 0 on success, 1 on a bad command line, an unreadable
input or a damaged/truncated input (first bad line on stderr).

See also: aloggrep, alogrm, alogclip, alogview
)";

constexpr ToolInfo kTool{"alogscan", kUsage};

}  // namespace

int main(int argc, char** argv) {
  ScanOptions scan;
  ScanReportOptions report;
  std::string in_file, sort;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (handleCommonOption(kTool, arg)) return 0;
    if (optionValue(arg, "--sort", sort)) {
      if (!parseScanSort(sort, report.sort)) {
        reportBadArgument(kTool, arg);
        return 1;
      }
    } else if (arg == "--appstat") {
      report.app_stats = true;
    } else if (arg == "-r" || arg == "--reverse") {
      report.reverse = true;
    } else if (arg == "-n" || arg == "--nocolors" || arg == "--nocolor") {
      report.colors = false;
    } else if (arg == "--rate_only") {
      report.rate_only = true;
    } else if (arg == "-l" || arg == "--lines") {
      report.sort = ScanSort::Lines;
    } else if (arg == "--noaux") {
      scan.no_aux = true;
    } else if (isAlogFileName(arg) && in_file.empty()) {
      in_file = arg;
    } else {
      reportBadArgument(kTool, arg);
      return 1;
    }
  }
  AlogReader reader;
  if (!openInput(kTool, in_file, reader)) return 1;
  // The original's rate-only scan counts each source as its app alone, as --noaux does.
  if (report.rate_only) scan.no_aux = true;
  AlogScanner scanner(scan);
  const bool progress = !report.rate_only;
  std::cout << "Scanning " << in_file << "... " << (progress ? "\n" : "");
  ScanProgress meter(std::cout);
  AlogEntry entry;
  AlogLineKind kind;
  while (reader.next(entry, kind)) {
    if (progress) meter.line();
    if (kind == AlogLineKind::Entry) scanner.add(entry);
  }
  if (progress) meter.finish();
  printScanReport(std::cout, scanner, report);
  return reportInputDamage(kTool, reader) ? 1 : 0;
}
