// The `ProcessConfig = ANTLER` block of a mission file (essentials.md §3.3): launch
// options and the Run lines, with their ExtraProcessParams and XConfig helpers resolved.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "MissionFile.h"
#include "RunLine.h"

struct AntlerLaunch {
  RunLine run;
  std::vector<std::string> extra_args;  // from ExtraProcessParams, in order
  std::vector<std::string> xterm_args;  // from XConfig; empty = the default look
};

struct AntlerConfig {
  int ms_between_launches = 1000;
  std::string executable_path;  // prefix for every program; empty = PATH search
  bool gentle_kill = true;      // children in their own process group
  bool enable_distributed = false;
  bool kill_on_db_disconnect = true;  // a drone stops its children when the DB goes away
  // Seconds a child gets to exit after SIGTERM before it is killed (our addition; the
  // original waits forever).
  double term_grace_period = 5.0;
  std::vector<AntlerLaunch> launches;  // in file order
  // "file:line: ..." for Run lines skipped or suspicious, missing helpers, bad values.
  std::vector<std::string> problems;

  // Nothing if the mission has no ANTLER block.
  static std::optional<AntlerConfig> fromMission(const MissionFile& mission);
};
