#include "CPARefinery.h"

#include <algorithm>
#include <vector>

#include "MBUtils.h"
#include "OF_Reflector.h"

namespace {

std::string shape(int course_points, int speed_points) {
  return "discrete @ course:" + intToString(course_points) + ",speed:" + intToString(speed_points);
}

int ceilDiv(int a, int b) { return (a + b - 1) / b; }

struct Cell {
  int c0, c1, s0, s1;  // inclusive point index bounds
};

}  // namespace

IvPFunction* buildCPAFunction(AOF_ContactCPA& aof, const CPABuildOptions& o,
                              std::string& warnings) {
  const int nc = aof.courseCount(), ns = aof.speedCount();
  if (nc == 0 || ns == 0) {
    warnings = "the domain has no course or no speed";
    return nullptr;
  }
  OF_Reflector reflector(&aof);
  if (!o.use_refinery) {
    reflector.setParam("uniform_piece", shape(o.plain_course_points, o.plain_speed_points));
    if (reflector.create() <= 0) warnings = reflector.getWarnings();
    return reflector.extractIvPFunction();
  }

  const int cw = ceilDiv(nc, std::max(1, o.course_cells));
  const int sw = ceilDiv(ns, std::max(1, o.speed_cells));
  std::vector<int> cls(static_cast<size_t>(nc) * ns);
  for (int c = 0; c < nc; ++c)
    for (int s = 0; s < ns; ++s) cls[static_cast<size_t>(c) * ns + s] = aof.plateauClass(c, s);
  auto at = [&](int c, int s) { return cls[static_cast<size_t>(c) * ns + s]; };

  int cells = 0, varying = 0;
  for (int c0 = 0; c0 < nc; c0 += cw) {
    for (int s0 = 0; s0 < ns; s0 += sw) {
      ++cells;
      const Cell cell{c0, std::min(nc, c0 + cw) - 1, s0, std::min(ns, s0 + sw) - 1};
      const int first = at(cell.c0, cell.s0);
      bool flat = first >= 0;
      for (int c = cell.c0; c <= cell.c1 && flat; ++c)
        for (int s = cell.s0; s <= cell.s1 && flat; ++s) flat = at(c, s) == first;
      if (flat) continue;
      ++varying;
      // The Reflector samples a piece at its corners and middle: if those five agree the
      // piece fits them exactly and smart refinement would leave it, so split it here.
      const int mc = (cell.c0 + cell.c1) / 2, ms = (cell.s0 + cell.s1) / 2;
      const int samples[] = {at(cell.c0, cell.s0), at(cell.c1, cell.s0), at(cell.c0, cell.s1),
                             at(cell.c1, cell.s1), at(mc, ms)};
      const bool hidden = std::all_of(std::begin(samples), std::end(samples),
                                      [&](int v) { return v == samples[0] && v >= 0; });
      if (!hidden) continue;
      reflector.setParam("refine_region",
                         "discrete @ course:" + intToString(cell.c0) + ":" + intToString(cell.c1) +
                             ",speed:" + intToString(cell.s0) + ":" + intToString(cell.s1));
      reflector.setParam("refine_piece", shape(std::max(1, cw / 3), std::max(1, sw / 2)));
    }
  }
  reflector.setParam("uniform_piece", shape(cw, sw));
  // The budget beyond the coarse cells goes to the worst-fitting pieces; flat cells fit
  // exactly and are never split.
  const int budget = std::max(0, o.max_pieces - cells);
  if (varying > 0 && budget > 0) {
    reflector.setParam("smart_amount", static_cast<double>(budget));
    reflector.setParam("smart_thresh", 1.0);
  }
  if (reflector.create() <= 0) warnings = reflector.getWarnings();
  return reflector.extractIvPFunction();
}
