// A community's lock-step settings, read from the mission file's global section
// (docs/lockstep.md) by the MOOSDB, which runs the clock, and by every app, which starts its
// own clock where the DB's starts:
//
//   LockStep             = true       opt in (MOOSTimeWarp is then ignored)
//   LockStepStart        = 1000000000 the clock's first value, Unix seconds, or `now`
//   LockStepSeed         = 0          base of every app's random seed
//   LockStepWaitFor      = a, b       clients to wait for besides the ANTLER block's apps
//   LockStepStartTimeout = 10         real seconds to wait for them before starting anyway
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "MissionFile.h"

struct LockStepSettings {
  // A fixed first value makes the absolute times in a log (dates in a mission hash, UTC
  // columns, DB_TIME) the same on every run: 2001-09-09 01:46:40 UTC.
  static constexpr double kDefaultStart = 1e9;

  double start = kDefaultStart;
  bool start_is_now = false;  // `LockStepStart = now`: `start` is the wall clock when read
  uint32_t seed = 0;
  std::vector<std::string> wait_for;
  double start_timeout = 10;

  // Nothing unless the global LockStep is true. A bad value keeps its default and adds a
  // "file: LockStepX: ..." line to `problems`.
  static std::optional<LockStepSettings> fromMission(const MissionFile& mission,
                                                     std::vector<std::string>* problems = nullptr);
};
