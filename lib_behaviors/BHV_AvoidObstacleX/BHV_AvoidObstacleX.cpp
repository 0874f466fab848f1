// BHV_AvoidObstacleX: the original's experimental variant's name; here the same behavior as V24
// (docs/avoid-obstacle.md).
#include "AvoidObstacleBehavior.h"

extern "C" IvPBehavior* createBehavior(std::string, IvPDomain domain) {
  return new AvoidObstacleBehavior(domain);
}
