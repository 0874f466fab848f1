// The convoy speed policy (users guide 43.3-43.5): five ranges that split the convoy range
// into correction modes, the set speed each asks for, and compression of the policy.
#pragma once

#include <string>
#include <utility>

enum class ConvoyMode { FullStop, Close, IdealClose, IdealFar, Far, FullLag };
std::string convoyModeName(ConvoyMode mode);  // "full_stop", "close", "ideal_close", ...

struct ConvoyPolicy {
  double full_stop = 20;
  double slower = 40;
  double ideal = -1;  // < 0: the midpoint of slower and faster
  double faster = 60;
  double full_lag = 80;
  double lag_speed_delta = 1;

  double idealRange() const { return ideal >= 0 ? ideal : (slower + faster) / 2; }
  // full_stop <= slower <= ideal <= faster <= full_lag; false with `why` otherwise.
  bool valid(std::string& why) const;
  // Every range but full_stop shrunk towards it by `compression` (capped at 0.9), as the
  // guide's example: 20/40/50/60/80 at 0.5 is 20/30/35/40/50.
  ConvoyPolicy compressed(double compression) const;

  // The mode at convoy range `convoy` (thresholds are inclusive upper bounds); the direct
  // range to the lead alone can ask for the safety full stop.
  ConvoyMode mode(double convoy, double direct) const;
  // The lead's speed in the steady band; below it falling to 0 at full_stop, above it
  // rising to lead + lag_speed_delta at full_lag.
  double setSpeed(double convoy, double direct, double lead_speed) const;
};

// Utilities at zero and at maximum speed of the speed function in each mode (guide table
// of 43.5); the peak, at the set speed, is 100.
std::pair<double, double> convoyEndUtilities(ConvoyMode mode);
