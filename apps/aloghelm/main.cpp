// aloghelm: the helm's life events, mode changes or behavior states from an .alog file.
#include <iostream>
#include <string>

#include "AlogReader.h"
#include "HelmReporter.h"
#include "PlusProgress.h"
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
  -l,--life      Show report on IvP Helm Life Events
  -b,--bhvs      Show helm behavior state changes
  -m,--modes     Show helm mode changes
  --watch=bhv    Watch a particular behavior for state change
  --nocolor      Turn off use of color coding
  --notrunc      Don't truncate MOOSVAR output (on by default)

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
      options.life = true;
    } else if (arg == "-m" || arg == "--modes") {
      options.modes = true;
    } else if (arg == "-b" || arg == "--bhvs") {
      options.behaviors = true;
    } else if (arg == "--nocolor" || arg == "--nocolors") {
      options.colors = false;
    } else if (arg == "--notrunc") {
      options.truncate = false;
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
  // The life events are the report unless another is asked for.
  if (!options.modes && !options.behaviors) options.life = true;
  if (options.modes || options.behaviors) options.life = false;
  AlogReader reader;
  if (!openInput(kTool, in_file, reader)) return 1;
  std::cout << "Processing on file : " << in_file << "\n";
  HelmReporter reporter(options, std::cout);
  AlogEntry entry;
  // The life report shows progress, as the original's does.
  PlusProgress progress(std::cout, options.life);
  while (reader.nextEntry(entry)) {
    reporter.add(entry);
    progress.at(reader.lineNumber());
  }
  progress.finish();
  // The original counts one line more than the file has (the read that meets the end).
  reporter.finish(reader.lineNumber() + 1);
  return reportInputDamage(kTool, reader) ? 1 : 0;
}
