// The objective function of a depth ceiling (guide ch. 32.3): the shape BHV_MaxDepth
// produces, and BHV_PeriodicSurface uses with the ceiling at the surface.
#pragma once

#include <string>

#include "IvPDomain.h"
#include "IvPFunction.h"

// Over "depth": utility 100 at `limit` (a hair less above it, so that the deepest allowed
// depth wins ties), falling linearly to 0 over the `basewidth` meters below it (at the
// next depth of the grid for 0), 0 deeper. `domain` must contain "depth" (other variables
// are ignored). Null, with the reason in `warnings`, if the function cannot be built.
IvPFunction* buildDepthLimitFunction(const IvPDomain& domain, double limit, double basewidth,
                                     std::string& warnings);
