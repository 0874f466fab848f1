// The heading utility that brings a vehicle back into its save polygon (guide 25.4, eq. 6):
// a heading whose ray meets the polygon scores by how short that ray is, from 100 for the
// shortest to 0 for the longest; a heading that misses it scores 0.
#pragma once

#include <vector>

#include "XYPolygon.h"

// One utility per heading of `headings`, for ownship at (x, y). All 100 when the rays that
// meet the polygon are equally long; all 0 when none does.
std::vector<double> recoveryHeadingUtilities(const XYPolygon& poly, double x, double y,
                                             const std::vector<double>& headings);
