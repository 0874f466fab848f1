// Turning the values of a one-variable function at every domain point into pieces.
#pragma once

#include <vector>

#include "IvPFunction.h"

// Builds a function over a one-variable domain whose value at point i is values[i], with as
// few pieces as a left-to-right sweep finds: each piece extends while the next point stays
// on the line through its first two points. The ZAIC tools compute their utility at every
// point and use this, so any combination of components comes out exact at the points.
// Returns null if the domain is not one variable or the sizes differ.
IvPFunction* buildOneVarFunction(const IvPDomain& domain, const std::vector<double>& values);
