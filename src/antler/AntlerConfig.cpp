#include "AntlerConfig.h"

#include <algorithm>
#include <cstdlib>
#include <limits>

#include "MBUtils.h"

namespace {

const char* kBlock = "ANTLER";

}  // namespace

std::optional<AntlerConfig> AntlerConfig::fromMission(const MissionFile& mission) {
  if (!mission.hasBlock(kBlock)) return std::nullopt;
  AntlerConfig config;
  auto problem = [&](int line, const std::string& what) {
    config.problems.push_back(mission.where(line) + ": " + what);
  };
  std::vector<ConfigParam> params = mission.block(kBlock);
  auto lineOf = [&](const std::string& name) {
    for (const ConfigParam& p : params)
      if (MOOSStrCmp(p.name, name)) return p.line;
    return 0;
  };

  if (auto v = mission.blockValue(kBlock, "MSBetweenLaunches")) {
    // atoi's reading, as the original's; strtol because atoi is undefined past int's range.
    // Negative pauses make no sense.
    const long ms = std::strtol(v->c_str(), nullptr, 10);
    config.ms_between_launches =
        static_cast<int>(std::clamp<long>(ms, 0, std::numeric_limits<int>::max()));
    if (!isNumber(*v))
      problem(lineOf("MSBetweenLaunches"),
              "MSBetweenLaunches expects milliseconds, not \"" + *v + "\"");
  }
  if (auto v = mission.blockValue(kBlock, "ExecutablePath"); v && !MOOSStrCmp(*v, "SYSTEMPATH")) {
    config.executable_path = *v;
    if (!config.executable_path.empty() && config.executable_path.back() != '/')
      config.executable_path += '/';
  }
  auto readBool = [&](const char* name, bool& target) {
    if (auto v = mission.blockValue(kBlock, name)) {
      if (MOOSStrCmp(*v, "true") || (isNumber(*v) && std::atof(v->c_str()) > 0))
        target = true;
      else if (MOOSStrCmp(*v, "false") || isNumber(*v))
        target = false;
      else
        problem(lineOf(name), std::string(name) + " expects true or false, not \"" + *v + "\"");
    }
  };
  readBool("GentleKill", config.gentle_kill);
  readBool("EnableDistributed", config.enable_distributed);
  readBool("KillOnDBDisconnect", config.kill_on_db_disconnect);
  if (auto v = mission.blockValue(kBlock, "TermGracePeriod")) {
    double seconds = 0;
    if (setNonNegDoubleOnString(seconds, *v))
      config.term_grace_period = seconds;
    else
      problem(lineOf("TermGracePeriod"), "TermGracePeriod expects seconds, not \"" + *v + "\"");
  }

  for (const ConfigParam& p : params) {
    if (!MOOSStrCmp(p.name, "Run")) continue;
    RunLineParse parsed = parseRunLine(p.value, p.line);
    for (const std::string& what : parsed.problems) problem(p.line, what);
    if (!parsed.run) continue;
    AntlerLaunch launch{*parsed.run, {}, {}};
    if (!launch.run.extra_params.empty()) {
      if (auto v = mission.blockValue(kBlock, launch.run.extra_params)) {
        for (const std::string& item : parseString(*v, ','))
          if (std::string arg = stripBlankEnds(item); !arg.empty())
            launch.extra_args.push_back(arg);
      } else {
        problem(p.line,
                "warning cannot find extra parameters named \"" + launch.run.extra_params + "\"");
      }
    }
    if (!launch.run.xconfig.empty()) {
      if (auto v = mission.blockValue(kBlock, launch.run.xconfig)) {
        for (const std::string& item : parseString(*v, ','))
          if (std::string arg = stripBlankEnds(item); !arg.empty())
            launch.xterm_args.push_back(arg);
      } else {
        problem(p.line,
                "warning: could not find resource string called \"" + launch.run.xconfig + "\"");
      }
    }
    config.launches.push_back(std::move(launch));
  }
  return config;
}
