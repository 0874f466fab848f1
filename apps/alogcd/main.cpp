// alogcd: tally the encounters, near misses and collisions reported in an .alog file.
#include <fstream>
#include <iostream>
#include <string>

#include "AlogReader.h"
#include "CollisionTally.h"
#include "PlusProgress.h"
#include "ToolCommandLine.h"

namespace {

constexpr std::string_view kUsage = R"(Usage:
  alogcd .alog [OPTIONS]

Synopsis:
  Scan an alog file for collision detection reports.
  Tally the totals and averages, and optionally create
  a file holding all the timestamps of events.

  By default, it scans for events defined by postings
  to the following three MOOS variables:

  (1) COLLISION
  (2) NEAR_MISS
  (3) ENCOUNTER

Options:
  -h,--help        Displays this help message
  -v,--version     Displays the current release version
  -t,--terse       One line: encounters/near misses/collisions
  --tfile=FILE     Write time,TYPE,cpa of each near miss and
                   collision to FILE

Returns:
  0 encounters were reported and no collisions
  1 the alog file was not found, not readable, or damaged
    (first bad line on stderr)
  2 collisions were reported
  3 no collisions and no encounters either
)";

constexpr ToolInfo kTool{"alogcd", kUsage};

}  // namespace

int main(int argc, char** argv) {
  std::string in_file, tfile;
  bool terse = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (handleCommonOption(kTool, arg)) return 0;
    if (arg == "-t" || arg == "--terse") {
      terse = true;
    } else if (optionValue(arg, "--tfile", tfile)) {
    } else if (isAlogFileName(arg) && in_file.empty()) {
      in_file = arg;
    } else {
      reportBadArgument(kTool, arg);
      return 1;
    }
  }
  AlogReader reader;
  if (!openInput(kTool, in_file, reader)) return 1;
  std::ofstream events;
  if (!tfile.empty()) {
    events.open(tfile);
    if (!events) {
      std::cerr << "alogcd: cannot write " << tfile << "\n";
      return 1;
    }
  }
  if (!terse) std::cout << "Analyzing collision encounters in file : " << in_file << "\n";
  CollisionTally tally;
  std::string event_line;
  AlogEntry entry;
  PlusProgress progress(std::cout, !terse);
  while (reader.nextEntry(entry)) {
    tally.add(entry, event_line);
    if (!event_line.empty() && events.is_open()) events << event_line << "\n";
    progress.at(reader.lineNumber());
  }
  progress.finish();
  if (terse) {
    tally.printTerse(std::cout);
  } else {
    // The original counts one line more than the file has (the read that meets the end).
    tally.printReport(std::cout, reader.lineNumber() + 1);
  }
  if (reportInputDamage(kTool, reader)) return 1;
  return tally.exitCode();
}
