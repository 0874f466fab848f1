// Builders for the shape-based string formats (users guide 71.4.2, 71.5.2, 71.5.3), also
// usable directly by behaviors. Angles are compass degrees; rotation is clockwise.
#pragma once

#include <vector>

#include "XYPolygon.h"
#include "XYSegList.h"

struct LawnmowerSpec {
  double x = 0;  // centre of the pattern
  double y = 0;
  double width = 0;       // extent across the rows before rotation (east-west)
  double height = 0;      // extent along north-south before rotation
  double lane_width = 0;  // spacing between rows
  bool rows_north_south = true;
  double startx = 0;  // the corner nearest this point becomes the first vertex
  double starty = 0;
  double degs = 0;  // rotation of the whole pattern about its centre
};
// An empty seglist if the dimensions are not all positive.
XYSegList buildLawnmower(const LawnmowerSpec& spec);

// "format=bowtie" (Delta mission, not in the guide, so the shape is our reading of its
// parameters): for each width in order, one bow tie centred on (x,y) and `height` tall,
// flown as its two crossing diagonals: top-left, bottom-right, top-right, bottom-left. The
// widths (wid1, wid2, wid3 in the file) nest bow ties of growing span into one survey.
// Empty if the height or any width is not positive, or no width is given.
XYSegList buildBowtie(double x, double y, double height, const std::vector<double>& widths);

// `pts` vertices at `radius` around (x,y), clockwise, the first due east of the centre;
// snap > 0 rounds the vertices. Empty if pts < 3 or radius <= 0.
XYPolygon buildRadialPoly(double x, double y, double radius, unsigned int pts, double snap = 0);

// An ellipse with full axis lengths `major` (along east before rotation) and `minor`,
// rotated by `degs`, as `pts` (>= 4) vertices clockwise. Empty on bad dimensions.
XYPolygon buildEllipsePoly(double x, double y, double major, double minor, double degs,
                           unsigned int pts, double snap = 0);
