// aloghelm: the helm's life events, mode changes or behavior states from an .alog file.
#include <iostream>
#include <string>

#include "AlogReader.h"
#include "HelmReporter.h"
#include "NumberFormat.h"
#include "ToolCommandLine.h"

namespace {

constexpr std::string_view kUsage = R"(Usage:
  aloghelm file.alog [OPTIONS] [MOOSVARS]

Synopsis:
  Report helm activity recorded in the given alog file:
  behavior life events, mode changes or behavior states.
  Other arguments name MOOS variables to be interleaved in
  the report as they occur (a trailing '*' matches a prefix).

Options:
  -h,--help      Displays this help message
  -v,--version   Displays the current release version
  -l,--life      Life events: spawnings and deaths (default)
  -m,--modes     Helm mode changes
  -b,--bhvs      Behavior states (active, running, idle, completed)
  --watch=BHV    Mark where behavior BHV changed state group
  --nocolor      No color coding
  --notrunc      Accepted for compatibility: lists are never truncated

Further Notes:
  The order of arguments is irrelevant; only the first alog
  file is used. Returns 0 on success, 1 on a bad command line,
  an unreadable input or a damaged/truncated input (first bad
  line on stderr).
)";

constexpr ToolInfo kTool{"aloghelm", kUsage};

}  // namespace

int main(int argc, char** argv) {
  HelmReportOptions options;
  std::string in_file;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (handleCommonOption(kTool, arg)) return 0;
    if (arg == "-l" || arg == "--life") {
      options.report = HelmReport::Life;
    } else if (arg == "-m" || arg == "--modes") {
      options.report = HelmReport::Modes;
    } else if (arg == "-b" || arg == "--bhvs") {
      options.report = HelmReport::Behaviors;
    } else if (arg == "--nocolor" || arg == "--nocolors") {
      options.colors = false;
    } else if (arg == "--notrunc") {
    } else if (optionValue(arg, "--watch", options.watch)) {
    } else if (isAlogFileName(arg)) {
      if (in_file.empty()) in_file = arg;
    } else if (!arg.empty() && arg[0] != '-') {
      options.interleaved.add(arg);
    } else {
      reportBadArgument(kTool, arg);
      return 1;
    }
  }
  AlogReader reader;
  if (!openInput(kTool, in_file, reader)) return 1;
  std::cout << "Processing on file : " << in_file << "\n";
  const bool life = options.report == HelmReport::Life;
  HelmReporter reporter(options, std::cout);
  AlogEntry entry;
  // The life report shows progress as the original does: six '+' per 100,000 lines.
  constexpr uint64_t kPlusLines = 100000 / 6;
  uint64_t pluses = 0;
  while (reader.nextEntry(entry)) {
    reporter.add(entry);
    if (life && reader.lineNumber() >= (pluses + 1) * kPlusLines) {
      std::cout << "+";
      if (++pluses % 6 == 0) std::cout << " (" << withCommas(pluses / 6 * 100000) << ") lines\n";
    }
  }
  if (life && pluses % 6 != 0) std::cout << "\n";
  reporter.finish(reader.lineNumber());
  return reportInputDamage(kTool, reader) ? 1 : 0;
}
