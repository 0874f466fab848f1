// pMissionMatrix's progress line: on a terminal one line redrawn in place,
//   [##########..........] 4/8  pass 3  fail 1  running 4  00:42
// elsewhere (a log, CI) one line per run as it ends.
#pragma once

#include <string>

struct MatrixProgress {
  int total = 0, done = 0, pass = 0, fail = 0, running = 0;
  double elapsed = 0;  // real seconds
};

// The in-place line, `width` characters of bar.
std::string progressLine(const MatrixProgress& p, int width = 20);
