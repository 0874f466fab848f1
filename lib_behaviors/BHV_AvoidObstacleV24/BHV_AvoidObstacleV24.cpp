// BHV_AvoidObstacleV24 (users guide ch. 24): the AvoidObstacle behavior.
#include "AvoidObstacleBehavior.h"

extern "C" IvPBehavior* createBehavior(std::string, IvPDomain domain) {
  return new AvoidObstacleBehavior(domain);
}
