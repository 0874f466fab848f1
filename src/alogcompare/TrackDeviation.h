// How far apart two runs' paths are: for each position of one run, the distance to the
// nearest point of the other run's path (its positions joined by straight segments). Time
// plays no part, so a slower vehicle on the same path deviates by nothing.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "RunLog.h"

struct TrackPoint {
  double time = 0;  // seconds after the alignment point
  double x = 0;
  double y = 0;
};

// The positions (`xvar`, then `yvar` within 10 ms) in log times [from, to], timed from
// `align`.
std::vector<TrackPoint> trackOf(const RunLog& log, const std::string& xvar, const std::string& yvar,
                                double align, double from, double to);

// Where a track was at `time` (interpolated), nullopt outside it.
std::optional<TrackPoint> positionAt(const std::vector<TrackPoint>& track, double time);

struct TrackDeviation {
  double max = 0;    // m: the largest distance from a point of `from` to the path `to`
  double mean = 0;   // m
  TrackPoint worst;  // the point of `from` that is farthest away
  size_t points = 0;
};

// Each point of `from` against the path `to` (nothing when either is empty).
TrackDeviation trackDeviation(const std::vector<TrackPoint>& from,
                              const std::vector<TrackPoint>& to);
