#include "ConvoyPolicy.h"

#include <algorithm>

#include "MBUtils.h"

std::string convoyModeName(ConvoyMode mode) {
  switch (mode) {
    case ConvoyMode::FullStop:
      return "full_stop";
    case ConvoyMode::Close:
      return "close";
    case ConvoyMode::IdealClose:
      return "ideal_close";
    case ConvoyMode::IdealFar:
      return "ideal_far";
    case ConvoyMode::Far:
      return "far";
    case ConvoyMode::FullLag:
      return "full_lag";
  }
  return "close";
}

bool ConvoyPolicy::valid(std::string& why) const {
  const double r[] = {full_stop, slower, idealRange(), faster, full_lag};
  const char* names[] = {"full_stop_convoy_range", "slower_convoy_range", "ideal_convoy_range",
                         "faster_convoy_range", "full_lag_convoy_range"};
  for (int i = 0; i < 5; ++i) {
    if (r[i] < 0) {
      why = std::string(names[i]) + " is negative";
      return false;
    }
    if (i > 0 && r[i] < r[i - 1]) {
      why = std::string(names[i]) + " (" + doubleToStringX(r[i]) + ") is below " + names[i - 1] +
            " (" + doubleToStringX(r[i - 1]) + ")";
      return false;
    }
  }
  return true;
}

ConvoyPolicy ConvoyPolicy::compressed(double compression) const {
  const double c = std::clamp(compression, 0.0, 0.9);
  auto shrink = [&](double r) { return full_stop + (r - full_stop) * (1 - c); };
  ConvoyPolicy p = *this;
  p.slower = shrink(slower);
  p.ideal = shrink(idealRange());
  p.faster = shrink(faster);
  p.full_lag = shrink(full_lag);
  return p;
}

ConvoyMode ConvoyPolicy::mode(double convoy, double direct) const {
  if (convoy <= full_stop || direct <= full_stop) return ConvoyMode::FullStop;
  if (convoy <= slower) return ConvoyMode::Close;
  if (convoy <= idealRange()) return ConvoyMode::IdealClose;
  if (convoy <= faster) return ConvoyMode::IdealFar;
  if (convoy <= full_lag) return ConvoyMode::Far;
  return ConvoyMode::FullLag;
}

double ConvoyPolicy::setSpeed(double convoy, double direct, double lead) const {
  switch (mode(convoy, direct)) {
    case ConvoyMode::FullStop:
      return 0;
    case ConvoyMode::Close:
      return slower > full_stop ? lead * (convoy - full_stop) / (slower - full_stop) : 0;
    case ConvoyMode::IdealClose:
    case ConvoyMode::IdealFar:
      return lead;
    case ConvoyMode::Far:
      return full_lag > faster ? lead + lag_speed_delta * (convoy - faster) / (full_lag - faster)
                               : lead + lag_speed_delta;
    case ConvoyMode::FullLag:
      return lead + lag_speed_delta;
  }
  return lead;
}

std::pair<double, double> convoyEndUtilities(ConvoyMode mode) {
  switch (mode) {
    case ConvoyMode::Close:
      return {50, 0};
    case ConvoyMode::IdealClose:
      return {25, 0};
    case ConvoyMode::IdealFar:
      return {0, 25};
    case ConvoyMode::Far:
      return {0, 50};
    case ConvoyMode::FullLag:
      return {0, 75};
    case ConvoyMode::FullStop:
      break;
  }
  return {0, 0};
}
