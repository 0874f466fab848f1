// alogmhash: the mission hash, odometry, duration and node name of an .alog file.
#include <iostream>
#include <string>

#include "AlogReader.h"
#include "MBUtils.h"
#include "MissionHashReport.h"
#include "ToolCommandLine.h"

namespace {

constexpr std::string_view kUsage = R"(Usage:
  alogmhash file.alog [OPTIONS]

Synopsis:
  alogmhash will read the one given alog file and
  parse for key values used in a .mhash cache file.

  If multiple MISSION_HASH values are present in
  the given log file, the posting value with the
  highest odometry distance is the one chosen. This
  guards against the situation where a shoreside
  re-starts after the logging has started and thus
  generates a new mission hash.

Options:
  -h,--help      Displays this help message
  -v,--version   Display current release version
  -t,--terse     terse output (No newline/CRLF)
  -m,--mhash     Report MHASH w/ longest odometry
  -o,--odo       Report total odometry
  -d,--duration  Report total duration
  -n,--name      Report node/vehicle name
  -u,--utc       Report UTC start time
  -a,--all       Report mhash,odo,dur,name
  --web,-w       Says where the full documentation is

Returns:
  0 if alog file ok.
  1 if alog file not ok: unable to open, or damaged/truncated
    (first bad line on stderr).

Further Notes:
  (1) The order of arguments is irrelevant.
  (2) Only last given .alog file is reported on.
)";

constexpr ToolInfo kTool{"alogmhash", kUsage};

enum class Pick { Verbose, MHash, Odo, Duration, Name, Utc, All };

}  // namespace

int main(int argc, char** argv) {
  std::string in_file;
  Pick pick = Pick::Verbose;
  bool terse = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (handleCommonOption(kTool, arg)) return 0;
    if (arg == "-t" || arg == "--terse") {
      terse = true;
    } else if (arg == "-m" || arg == "--mhash") {
      pick = Pick::MHash;
    } else if (arg == "-o" || arg == "--odo") {
      pick = Pick::Odo;
    } else if (arg == "-d" || arg == "--duration") {
      pick = Pick::Duration;
    } else if (arg == "-n" || arg == "--name") {
      pick = Pick::Name;
    } else if (arg == "-u" || arg == "--utc") {
      pick = Pick::Utc;
    } else if (arg == "-a" || arg == "--all") {
      pick = Pick::All;
    } else if (isAlogFileName(arg)) {
      in_file = arg;  // the last one given counts
    } else {
      reportBadArgument(kTool, arg);
      return 1;
    }
  }
  AlogReader reader;
  if (!openInput(kTool, in_file, reader)) return 1;
  MissionHashReport report;
  AlogEntry entry;
  while (reader.nextEntry(entry)) report.add(entry);
  const MissionHashSummary s = report.summary();
  std::string line;
  // The single values as the original prints them: no key, odometry and duration with up to
  // one decimal, the UTC start from the header when no MISSION_HASH gave one.
  switch (pick) {
    case Pick::Verbose:
      report.print(std::cout, in_file, reader.lineNumber());
      break;
    case Pick::MHash:
      line = s.mhash;
      break;
    case Pick::Odo:
      line = doubleToStringX(s.odometry, 1);
      break;
    case Pick::Duration:
      line = doubleToStringX(s.duration, 1);
      break;
    case Pick::Name:
      line = s.name;
      break;
    case Pick::Utc:
      line = !s.utc.empty()      ? s.utc
             : reader.logStart() ? doubleToStringX(*reader.logStart(), 3)
                                 : "";
      break;
    case Pick::All: {
      // The summary line carries whole seconds of the MISSION_HASH's UTC (none without one).
      std::string utc = s.utc;
      line = "mhash=" + s.mhash + ",odo=" + doubleToString(s.odometry, 1) +
             ",duration=" + doubleToString(s.duration, 1) + ",name=" + s.name +
             ",utc=" + biteString(utc, '.') + ",xhash=" + MissionHashReport::xhash(s);
      break;
    }
  }
  if (pick != Pick::Verbose) std::cout << line << (terse ? "" : "\n");
  return reportInputDamage(kTool, reader) ? 1 : 0;
}
