// IVPHELM_LIFE_EVENT posts: a behavior was spawned, died, or a spawn was aborted
// (guide §7.7.4).
#pragma once

#include <string>

struct LifeEvent {
  double time = 0;  // seconds since helm start
  unsigned long iteration = 0;
  std::string behavior;  // empty for an abort
  std::string type;
  std::string event;  // "spawn", "death" or "abort"
  std::string seed;   // "helm startup" or the spawning update

  // "time=814.09, iter=3217, bname=..., btype=..., event=spawn, seed=..." - the seed comes
  // last because it may itself contain commas.
  std::string toString() const;
};
