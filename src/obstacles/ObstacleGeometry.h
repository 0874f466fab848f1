// Plane geometry on convex obstacle polygons that the obstacle apps and the avoidance
// behavior share.
#pragma once

#include "XYPolygon.h"

// The polygon pushed out by `dist`: every edge moved `dist` along its outward normal, the
// moved edges joined by straight segments (a bevel, not an arc). Two vertices per original
// vertex, as the original's AvoidObstacle buffer polygons are drawn ("ob_3_mid_poly"). The
// label and colors are not copied. `dist` <= 0 returns the polygon's vertices unchanged.
XYPolygon bufferedPolygon(const XYPolygon& poly, double dist);

// Least distance between two polygons: 0 when they touch or overlap.
double polygonDistance(const XYPolygon& a, const XYPolygon& b);

// An octagon of `radius` (centre to vertex) around (x, y), its vertices at compass bearings
// 22.5, 67.5, ... degrees, clockwise (flat top, bottom and sides, as gen_obstacles makes
// them), each rounded to a multiple of `snap` when snap > 0.
XYPolygon octagon(double x, double y, double radius, double snap);
