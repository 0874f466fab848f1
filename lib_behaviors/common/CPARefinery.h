// Building a contact behavior's course x speed function with the Reflector (users guide
// ch. 11-12; the "CPA refinery" of 38.8 and 39.1). A CPA objective is flat over most of the
// domain (all clear, or a certain collision) and ramps in between; uniform pieces fine
// enough for the ramp waste most of their fits on the flat parts. The refinery rates every
// point once, tiles the domain in coarse cells, and lets the Reflector's smart refinement
// spend the piece budget on the cells that are not flat; a cell whose corners and middle
// (the Reflector's samples) agree although its interior does not is refined by region, so
// no thin band of collisions hides inside a flat-looking piece.
#pragma once

#include <string>

#include "AOF_ContactCPA.h"
#include "IvPFunction.h"

struct CPABuildOptions {
  bool use_refinery = true;
  int course_cells = 24;  // coarse cells along course (refinery) ...
  int speed_cells = 3;    // ... and along speed
  int max_pieces = 120;   // the refinery's piece budget
  // Without the refinery: uniform pieces of this many points along course and speed.
  int plain_course_points = 8;
  int plain_speed_points = 3;
};

// A new function (caller owns it), or nullptr with the Reflector's reasons in `warnings`.
IvPFunction* buildCPAFunction(AOF_ContactCPA& aof, const CPABuildOptions& options,
                              std::string& warnings);
