// The IvP functions a helm posted (BHV_IPF, the original's packets and text:
// lib_ivpcore/IvPFunctionPackets.h and IvPFunctionCodec.h), for alogview's IPF pane: at any
// time, every function of the latest helm iteration up to then, sampled on a grid so the
// page can draw it as the original's alogview does (guide 88.10: a surface over course, the
// angle, and speed, the radius, its height and color the utility, with a pin at the helm's
// decision; a curve for functions of depth), and the collective function, the weighted sum.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "AlogFileIndex.h"

struct IpfSample {
  std::string behavior;
  long iteration = 0;
  double pwt = 0;
  int pieces = 0;
  std::string x_var, y_var;    // "course" and "speed"; y_var "" for one variable
  std::vector<double> xs, ys;  // the native values sampled along each variable
  std::vector<double> values;  // values[iy * xs.size() + ix]; unweighted (collective: summed)
  double min = 0, max = 0;     // over the points that lie in a piece
};

struct IpfFrame {
  long iteration = -1;
  double time = -1;  // the log's time of the functions
  std::vector<IpfSample> functions;
  std::optional<IpfSample> collective;  // over course and speed, when any function has them
};

class IpfTimeline {
 public:
  // Course is sampled every `course_step` degrees; other variables at up to `max_points`.
  explicit IpfTimeline(const AlogFileIndex& log, double course_step = 4, int max_points = 41)
      : log_(log), course_step_(course_step), max_points_(max_points) {}

  // The functions of the latest helm iteration posted at or before the log's time `t`.
  IpfFrame frameAt(double t) const;

 private:
  const AlogFileIndex& log_;
  double course_step_;
  int max_points_;
};
