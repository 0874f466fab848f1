// The obstacle file gen_obstacles writes and uFldObstacleSim reads (users guide 61.2.3):
//
//   # gen_obstacles --poly=30,-20:30,-140:120,-140:120,-20 --amt=5 ... --meter
//   region    = pts={30,-20:30,-140:120,-140:120,-20}
//   min_range = 20
//   min_size  = 6
//   max_size  = 10
//   poly = pts={107,-101:112,-106:...},label=ob_0
//
// The header lines keep what a regeneration (uFldObstacleSim's reset) needs; the polygons
// are the ground truth. Comment lines other than the first, and blank lines, are skipped.
#pragma once

#include <string>
#include <vector>

#include "ObstacleSpec.h"
#include "XYPolygon.h"

struct ObstacleField {
  std::string command;  // the first comment line's text after "# " (the generating command)
  XYPolygon region;     // empty when the file names none
  double min_range = 0;
  double min_size = 0;
  double max_size = 0;
  std::vector<ObstacleSpec> obstacles;
};

struct ObstacleFileResult {
  ObstacleField field;
  std::vector<std::string> errors;  // "line N: why", one per line refused
};

ObstacleFileResult parseObstacleFile(const std::string& text);
// The file's text: the command comment (if any), the header, one poly line per obstacle
// (vertices at `precision` decimals). parseObstacleFile reads it back to the same field.
std::string obstacleFileText(const ObstacleField& field, int precision = 2);
