// What the helm knows about itself after an iteration: the content of IVPHELM_SUMMARY and of
// pHelmIvP's appcast report (guide §5.6, §47.6).
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "IvPDomain.h"

struct BehaviorStatus {
  std::string name;
  double entered = 0;      // helm-local time the behavior entered its present state
  double entered_utc = 0;  // the same moment as the helm's UTC time
  double pwt = 0;          // active behaviors: this iteration's priority weight
  int pieces = 0;          // active behaviors: pieces of this iteration's function
  std::string updates;     // "good/bad" for a behavior with an updates variable, else "n/a"
};

// The latest post to one variable by a behavior, for the appcast's posts table.
struct BehaviorPost {
  std::string behavior;
  double time = 0;  // helm-local
  unsigned long iteration = 0;
  std::string value;
};

struct HelmStatus {
  unsigned long iteration = 0;  // DRIVE iterations so far
  double time = 0;              // helm-local time of that iteration
  double utc_time = 0;
  int ofnum = 0;  // IvP functions in the iteration's solve
  int pieces_formed = 0;
  int pieces_cached = 0;  // always 0: no function is cached
  int warnings = 0;
  // Seconds at the original's 0.01 s resolution; the maxima over all iterations.
  double solve_time = 0, create_time = 0, loop_time = 0;
  double max_solve_time = 0, max_create_time = 0, max_loop_time = 0;
  double total_create_time = 0;  // summed over all iterations
  bool halted = false;           // all-stop on a behavior error
  std::string halt_msg;
  IvPDomain domain;
  // Domain variable -> decision, in domain order; a variable without one is missing.
  std::vector<std::pair<std::string, double>> decision;
  bool decided = false;                                    // a decision was made at all
  std::vector<std::pair<std::string, std::string>> modes;  // mode variable -> value
  std::vector<BehaviorStatus> active, running, idle, disabled, completed;
  std::vector<std::string> spawnable;  // template names
  std::vector<std::string> hold_on_apps;
  std::map<std::string, BehaviorPost> posts;  // by variable
};
