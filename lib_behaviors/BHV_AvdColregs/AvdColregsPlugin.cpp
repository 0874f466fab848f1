// The factory of every AvdColregs plugin name; `name` is the type the helm asked for.
#include "BHV_AvdColregs.h"

extern "C" IvPBehavior* createBehavior(std::string name, IvPDomain domain) {
  return new BHV_AvdColregs(domain, name);
}
