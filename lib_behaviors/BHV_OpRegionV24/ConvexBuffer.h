// A convex polygon grown outward by a distance (guide 25.3.1, save_dist and halt_dist):
// every edge moved out by it, the corners rounded on arcs of that radius, as the guide's
// save and halt polygons around its core polygon.
#pragma once

#include "XYPolygon.h"

// `poly` must be convex; distance 0 gives it back unchanged. Corner arcs get a vertex at
// least every 30 degrees.
XYPolygon bufferConvexPolygon(const XYPolygon& poly, double distance);
