// Closest point of approach between two constant-velocity tracks (ownship and contact),
// in the compass convention of AngleUtils.h.
#pragma once

struct CPAResult {
  double range = 0;  // metres at the closest approach
  double time = 0;   // seconds from now until it (0 if opening or parallel)
};

// With max_time >= 0 the search is limited to [0, max_time] seconds.
CPAResult computeCPA(double osx, double osy, double osh, double osv, double cnx, double cny,
                     double cnh, double cnv, double max_time = -1);

// Closest approach of a moving point to a stationary one.
CPAResult computeCPAToPoint(double osx, double osy, double osh, double osv, double px, double py,
                            double max_time = -1);
