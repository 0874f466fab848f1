// A closed time interval [min, max] over the time column, as the tools take it from the
// command line ("alogclip in.alog 50 150").
#pragma once

struct TimeWindow {
  double min = 0;
  double max = 0;
  bool contains(double t) const { return t >= min && t <= max; }
  bool before(double t) const { return t < min; }
};
