// Convex hull of a set of points (e.g. obstacle lidar returns into a polygon).
#pragma once

#include "XYPolygon.h"
#include "XYSegList.h"

// Empty polygon if fewer than three non-collinear points.
XYPolygon convexHull(const XYSegList& points);
