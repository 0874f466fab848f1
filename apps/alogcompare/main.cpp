// alogcompare: two runs of one mission side by side, within tolerances (docs/alogcompare.md).
#include <iostream>
#include <string>

#include "MBUtils.h"
#include "RunComparison.h"
#include "ToolCommandLine.h"

namespace {

constexpr std::string_view kUsage = R"(Usage:
  alogcompare A.alog B.alog --vars=VAR[,VAR...] [OPTIONS]

Synopsis:
  Line two runs of a mission up on an alignment event and compare
  them: the mission events (each change of value of the --vars
  variables) matched variable by variable, their order and their
  times after the alignment event, the paths (NAV_X/NAV_Y), and
  which variables each run posted. Every difference beyond the
  tolerances is listed. Logs may be .alog or .alog.gz.

Options:
  -h,--help              Displays this help message
  -v,--version           Displays the current release version
  -w,--web               Says where the full documentation is
  --vars=V1,V2,...       Variables whose changes are the events
                         (a trailing '*' matches any suffix)
  --align=VAR=VALUE      Time 0 of each run: the first post of VAR
                         with VALUE (default DEPLOY=true)
  --end=VAR=VALUE        Close the window at the first such post
                         after the alignment (default: log end)
  --end_margin=SECS      Seconds after the end event still in the
                         window (default 1)
  --time_tol=SECS        Allowed time difference (default 2) ...
  --time_pct=PCT         ... plus PCT % of the event's mission time
                         (default 3)
  --order_slack=SECS     Events closer than this may swap (0.5)
  --value_tol=TOL        Numbers in event values: TOL apart, or TOL%
                         of the larger (default 0: exact)
  --value_tol=VAR:TOL    The same for one variable
  --track=XVAR,YVAR      The position variables (NAV_X,NAV_Y)
  --notrack              No path comparison
  --track_tol=METRES     Largest distance of a position from the
                         other run's path (default 5)
  --presence=P1,P2,...   Variables both runs must have posted
  -q,--quiet             Print only the differences

Returns 0 when the runs are the same within the tolerances, 1 when
they differ, 2 on a bad command line or an unreadable log.
)";

constexpr ToolInfo kTool{"alogcompare", kUsage};

bool bad(const std::string& arg) {
  reportBadArgument(kTool, arg);
  return false;
}

// Fills `o` and the two paths from the command line; false after reporting a bad argument.
bool parseArguments(int argc, char** argv, CompareOptions& o, std::string& a, std::string& b,
                    bool& quiet, bool& done) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    std::string v;
    if (handleCommonOption(kTool, arg)) return done = true;
    if (arg == "-q" || arg == "--quiet") {
      quiet = true;
    } else if (arg == "--notrack") {
      o.track = false;
    } else if (optionValue(arg, "--vars", v)) {
      for (const std::string& p : parseString(v, ',')) o.event_vars.push_back(stripBlankEnds(p));
    } else if (optionValue(arg, "--presence", v)) {
      for (const std::string& p : parseString(v, ',')) o.presence.push_back(stripBlankEnds(p));
    } else if (optionValue(arg, "--align", v)) {
      if (!o.align.parse(v)) return bad(arg);
    } else if (optionValue(arg, "--end", v)) {
      EventSpec end;
      if (!end.parse(v)) return bad(arg);
      o.end = end;
    } else if (optionValue(arg, "--track", v)) {
      const auto xy = parseString(v, ',');
      if (xy.size() != 2) return bad(arg);
      o.track_x = stripBlankEnds(xy[0]);
      o.track_y = stripBlankEnds(xy[1]);
    } else if (optionValue(arg, "--value_tol", v)) {
      const auto colon = v.rfind(':');
      ValueTolerance tol;
      if (!tol.parse(colon == std::string::npos ? v : v.substr(colon + 1))) return bad(arg);
      if (colon == std::string::npos)
        o.value_tol = tol;
      else
        o.var_value_tol[stripBlankEnds(v.substr(0, colon))] = tol;
    } else if (numberOption(arg, "--end_margin", 0, o.end_margin) ||
               numberOption(arg, "--time_tol", 0, o.time_abs) ||
               numberOption(arg, "--time_pct", 0, o.time_pct) ||
               numberOption(arg, "--order_slack", 0, o.order_slack) ||
               numberOption(arg, "--track_tol", 0, o.track_tol)) {
    } else if (!arg.empty() && arg[0] != '-' && (a.empty() || b.empty())) {
      (a.empty() ? a : b) = arg;
    } else {
      return bad(arg);
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CompareOptions options;
  std::string path_a, path_b;
  bool quiet = false, done = false;
  if (!parseArguments(argc, argv, options, path_a, path_b, quiet, done)) return 2;
  if (done) return 0;
  if (path_a.empty() || path_b.empty()) {
    std::cerr << "alogcompare: two logs are needed (see alogcompare --help)\n";
    return 2;
  }
  if (options.event_vars.empty()) {
    std::cerr << "alogcompare: no --vars given (see alogcompare --help)\n";
    return 2;
  }
  RunLog a, b;
  std::string error;
  for (auto [log, path] : {std::pair{&a, &path_a}, std::pair{&b, &path_b}}) {
    if (!log->read(*path, options.wanted(), error)) {
      std::cerr << "alogcompare: " << error << "\n";
      return 2;
    }
  }
  const CompareReport report = compareRuns(a, b, options);
  if (quiet) {
    for (const std::string& p : report.problems) std::cout << p << "\n";
  } else {
    printReport(std::cout, report, options);
  }
  return report.ok() ? 0 : 1;
}
