// What the depth-behavior helm tests share: the Delta mission's helm domain, and a
// constant speed so that a depth behavior's helm has a speed to decide.
#pragma once

#include <string>

#include "IvPDomain.h"

// Delta's depth:0:500:501 and, optionally, a speed in 0.1 m/s steps.
inline IvPDomain depthDomain(bool with_speed) {
  IvPDomain domain;
  domain.addDomain("depth", 0, 500, 501);
  if (with_speed) domain.addDomain("speed", 0, 4, 41);
  return domain;
}

inline const std::string kSpeed2 =
    "Behavior = BHV_ConstantSpeed\n{\n name = spd\n speed = 2\n duration = no-time-limit\n}\n";
