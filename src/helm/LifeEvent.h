// IVPHELM_LIFE_EVENT posts: a behavior was spawned, died, or a spawn was aborted
// (guide §7.7.4), in the original's text.
#pragma once

#include <string>

struct LifeEvent {
  double time = 0;  // seconds since helm start
  unsigned long iteration = 0;
  std::string behavior;
  std::string type;
  std::string event;  // "spawn", "death" or "abort"
  std::string seed;   // spawn and abort: "helm_startup" or the spawning update

  // As the original writes it, leading "iter=0" included:
  // "iter=0,time=35.03, bname=waypt_survey, btype=BHV_Waypoint, event=spawn,
  //  seed=helm_startup,iter=1"; a death has no seed: "..., event=death,iter=2586".
  std::string toString() const;
};
