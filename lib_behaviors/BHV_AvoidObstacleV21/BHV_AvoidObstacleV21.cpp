// BHV_AvoidObstacleV21: the guide's ch. 58 name (buffer_dist, OBM_RESOLVED); the same behavior as
// V24 (docs/avoid-obstacle.md).
#include "AvoidObstacleBehavior.h"

extern "C" IvPBehavior* createBehavior(std::string, IvPDomain domain) {
  return new AvoidObstacleBehavior(domain);
}
