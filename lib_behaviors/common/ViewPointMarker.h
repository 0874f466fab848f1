// The points a transit behavior shows on VIEW_POINT (its next point, a steering point):
// labelled "<vehicle>'s <what>", typed by the behavior and sourced to its name.
#pragma once

#include <string>

#include "XYPoint.h"

// `point` with label "<vname>'s <what>", type `type`, source `source` and `active`.
XYPoint viewPointMarker(XYPoint point, const std::string& vname, const std::string& what,
                        const std::string& type, const std::string& source, bool active);
