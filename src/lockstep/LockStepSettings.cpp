#include "LockStepSettings.h"

#include "MBUtils.h"
#include "MOOSTime.h"

std::optional<LockStepSettings> LockStepSettings::fromMission(const MissionFile& mission,
                                                              std::vector<std::string>* problems) {
  auto problem = [&](const std::string& what) {
    if (problems) problems->push_back(mission.path() + ": " + what);
  };
  bool on = false;
  if (auto v = mission.global("LockStep")) {
    if (!setBooleanOnString(on, *v)) problem("LockStep = " + *v + ": expected true or false");
  }
  if (!on) return std::nullopt;

  LockStepSettings s;
  if (auto v = mission.global("LockStepStart")) {
    double start = 0;
    if (MOOSStrCmp(*v, "now")) {
      s.start_is_now = true;
      s.start = MOOSRealTime();
    } else if (isNumber(*v) && setDoubleOnString(start, *v) && start > 0) {
      s.start = start;
    } else {
      problem("LockStepStart = " + *v + ": expected Unix seconds above 0 or `now`");
    }
  }
  if (auto v = mission.global("LockStepSeed")) {
    double seed = 0;
    if (isNumber(*v) && setDoubleOnString(seed, *v) && seed >= 0 && seed <= 4294967295.0 &&
        seed == static_cast<double>(static_cast<uint32_t>(seed)))
      s.seed = static_cast<uint32_t>(seed);
    else
      problem("LockStepSeed = " + *v + ": expected a whole number from 0 to 4294967295");
  }
  for (const ConfigParam& p : mission.globals()) {
    if (!MOOSStrCmp(p.name, "LockStepWaitFor")) continue;
    for (const std::string& name : parseString(removeWhite(p.value), ','))
      if (!name.empty()) s.wait_for.push_back(name);
  }
  if (auto v = mission.global("LockStepStartTimeout")) {
    double t = 0;
    if (isNumber(*v) && setDoubleOnString(t, *v) && t >= 0)
      s.start_timeout = t;
    else
      problem("LockStepStartTimeout = " + *v + ": expected seconds (>= 0)");
  }
  return s;
}
