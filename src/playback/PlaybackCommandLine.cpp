#include "PlaybackCommandLine.h"

#include "MBUtils.h"

const char* const kPlaybackHelp = R"(Usage: uPlayback file.alog [mission.moos] [OPTIONS]

Replays an .alog (or .alog.gz) into a running MOOSDB, each entry under the variable and
source it was logged with, at the pace of the log times x the speed, so uXMS, uMAC and the
viewer see the past mission as if it were running. Headless: commands come from the terminal
(keys) or from PLAYBACK_CMD.

Options:
  --host=<host> --port=<port>  the MOOSDB (default localhost:9000, or the mission file's)
  --speed=<x>, --warp=<x>      x the log's own pace (default 1; 0: as fast as possible)
  --start=<secs>               log time to start from (seconds after LOGSTART)
  --end=<secs>                 log time to stop after
  --var=<pattern>              replay only these variables (repeatable; * and ? wildcards)
  --novar=<pattern>            not these variables (repeatable)
  --src=<pattern>              only what these apps posted (repeatable)
  --nosrc=<pattern>            not what these apps posted (repeatable)
  --paused                     start paused
  --stamp=now|log              time stamps: the current MOOS time (default, as the original)
                               or the log's own MOOS time (LOGSTART + entry time)
  --name=<name>                the client name (default uPlayback)
  --quiet                      no status line
  -h, --help    -v, --version

Commands (keys on a terminal, lines on a pipe, or posted to PLAYBACK_CMD):
  p, space, toggle   pause / resume        pause, resume
  s, step            the next instant of the log, then paused
  +, -               double / halve the speed          speed=<x>
  seek=<secs>        jump to that log time             q, quit

Posts PLAYBACK_DB_TIME = the log time of each batch, before the batch.
)";

namespace {
bool value(const std::string& arg, const std::string& name, std::string& out) {
  if (!strBegins(arg, name + "=")) return false;
  out = arg.substr(name.size() + 1);
  return true;
}
}  // namespace

std::optional<PlaybackCommandLine> PlaybackCommandLine::parse(const std::vector<std::string>& args,
                                                              std::string& error) {
  PlaybackCommandLine c;
  for (const std::string& a : args) {
    std::string v;
    double d = 0;
    auto number = [&](double& into, double min) {
      if (!setDoubleOnString(d, v) || d < min) return error = "bad " + a, false;
      into = d;
      return true;
    };
    if (a == "-h" || a == "--help") {
      c.help = true;
    } else if (a == "-v" || a == "--version") {
      c.version = true;
    } else if (value(a, "--host", v)) {
      c.host = v;
    } else if (value(a, "--port", v)) {
      double p = 0;
      if (!number(p, 1) || p > 65535) return error = "bad " + a, std::nullopt;
      c.port = static_cast<int>(p);
      c.port_given = true;
    } else if (value(a, "--speed", v) || value(a, "--warp", v)) {
      if (!number(c.options.speed, 0)) return std::nullopt;
    } else if (value(a, "--start", v)) {
      if (!number(c.options.start, -1e12)) return std::nullopt;
    } else if (value(a, "--end", v)) {
      double e = 0;
      if (!number(e, -1e12)) return std::nullopt;
      c.options.end = e;
    } else if (value(a, "--var", v)) {
      c.filter.vars.push_back(v);
    } else if (value(a, "--novar", v)) {
      c.filter.novars.push_back(v);
    } else if (value(a, "--src", v)) {
      c.filter.srcs.push_back(v);
    } else if (value(a, "--nosrc", v)) {
      c.filter.nosrcs.push_back(v);
    } else if (a == "--paused") {
      c.options.paused = true;
    } else if (value(a, "--stamp", v)) {
      if (v != "now" && v != "log") return error = "bad " + a + " (now or log)", std::nullopt;
      c.log_stamps = v == "log";
    } else if (value(a, "--name", v)) {
      c.name = v;
    } else if (a == "--quiet") {
      c.quiet = true;
    } else if (strBegins(a, "-")) {
      return error = "unknown option " + a + " (see --help)", std::nullopt;
    } else if (strEnds(a, ".moos") || strEnds(a, ".moos++")) {
      c.mission = a;
    } else if (c.alog.empty()) {
      c.alog = a;
    } else {
      return error = "more than one log given (" + c.alog + ", " + a + ")", std::nullopt;
    }
  }
  if (c.alog.empty() && !c.help && !c.version)
    return error = "no .alog given (see --help)", std::nullopt;
  return c;
}
