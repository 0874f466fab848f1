#include "ChildCommand.h"

#include "MBUtils.h"

std::string programName(const AntlerLaunch& launch, const AntlerConfig& config) {
  const RunLine& run = launch.run;
  if (MOOSStrCmp(run.path, "SYSTEM")) return run.program;
  if (!run.path.empty())
    return run.path.back() == '/' ? run.path + run.program : run.path + "/" + run.program;
  return config.executable_path + run.program;
}

ChildCommand childCommand(const AntlerLaunch& launch, const std::string& program,
                          const std::string& mission_file) {
  ChildCommand c{program, {}};
  if (!launch.run.inhibit_moos_params) c.args = {mission_file, launch.run.moos_name};
  c.args.insert(c.args.end(), launch.extra_args.begin(), launch.extra_args.end());
  return c;
}

ChildCommand xtermCommand(const AntlerLaunch& launch, const std::string& program,
                          const std::string& mission_file, int launch_counter) {
  ChildCommand c{"xterm", launch.xterm_args};
  if (c.args.empty()) {
    std::string fg = "#000000", bg = "#DDDDFF";
    if (MOOSStrCmp(launch.run.program, "MOOSDB")) {
      fg = "#FFFFFF";
      bg = "#003300";
    } else if (MOOSStrCmp(launch.run.program, "iRemote")) {
      fg = "#FFFFFF";
      bg = "#CC0000";
    }
    c.args = {"-geometry",
              "80x12+2+" + std::to_string(50 * launch_counter),
              "+sb",
              "-fg",
              fg,
              "-bg",
              bg,
              "-T",
              launch.run.program + " as MOOSName \"" + launch.run.moos_name + "\""};
  }
  c.args.push_back("-e");
  ChildCommand inner = childCommand(launch, program, mission_file);
  c.args.push_back(inner.program);
  c.args.insert(c.args.end(), inner.args.begin(), inner.args.end());
  return c;
}
