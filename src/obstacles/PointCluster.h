// The sensed points of one obstacle (users guide 58.2.1): TRACKED_FEATURE points sharing a
// label, held first-in first-out up to a count and an age, and the polygon they make, their
// convex hull or, in lasso mode, a regular polygon around their mean.
#pragma once

#include <deque>

#include "XYPolygon.h"

struct ClusterShape {
  bool lasso = false;
  unsigned int lasso_points = 6;
  double lasso_radius = 5;
};

class PointCluster {
 public:
  // `time` is the receipt time (the message carries none).
  void addPoint(double x, double y, double time, unsigned int max_points);
  // Drops points older than max_age seconds at `now`; true if any went.
  bool dropOld(double now, double max_age);
  bool empty() const { return m_points.empty(); }
  unsigned int size() const { return static_cast<unsigned int>(m_points.size()); }
  // The current polygon: empty (size 0) while the hull has fewer than three corners, that
  // is, fewer than three points not all on one line.
  XYPolygon polygon(const ClusterShape& shape) const;

 private:
  struct Point {
    double x, y, time;
  };
  std::deque<Point> m_points;
};
