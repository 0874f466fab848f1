// A run's mission events: each change of value of the watched variables inside the window
// being compared, timed from the run's alignment point (the moment both runs count as the
// same, such as the DEPLOY=true poke).
#pragma once

#include <string>
#include <vector>

#include "NamePattern.h"
#include "RunLog.h"

struct MissionEvent {
  double time = 0;  // seconds after the alignment point
  std::string var;
  std::string value;
};

struct EventWindow {
  double align = 0;  // log time of the alignment point
  double end = 0;    // log time the window closes (inclusive)
};

// Posts of variables `vars` matches whose value differs from that variable's previous
// value in the log (posts before the window count as "previous" but are no events), in
// time order. A repeated value is no event: the original's logs repeat lines.
std::vector<MissionEvent> missionEvents(const RunLog& log, const NamePatternList& vars,
                                        const EventWindow& window);
