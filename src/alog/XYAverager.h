// alogavg's logic: from "x y" lines, per distinct x the mean, min, max and population
// standard deviation of y. Memory is per distinct x, not per line.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <map>
#include <string>

class XYAverager {
 public:
  // Adds one "x y" line; false if it does not hold two numbers (blank lines are fine).
  bool addLine(std::string_view line);
  // One row per x, ordered by x: x, mean, min, max, standard deviation; with `spread` the
  // mean's distance to the min and to the max instead of those two. Padded, numbers have up
  // to 6 decimals and the columns line up two blanks apart (the original's layout);
  // unpadded they have 6 significant digits, one blank apart.
  void print(std::ostream& os, bool padded, bool spread = false) const;

 private:
  struct Stats {
    uint64_t n = 0;
    double mean = 0;
    double m2 = 0;  // Welford's running sum of squared deviations
    double min = 0;
    double max = 0;
  };
  std::map<double, Stats> by_x_;
};
