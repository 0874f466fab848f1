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
  // Columns padded to line up, or single-space separated with `padded` false.
  void print(std::ostream& os, bool padded) const;

 private:
  struct Stats {
    std::string x_text;
    uint64_t n = 0;
    double mean = 0;
    double m2 = 0;  // Welford's running sum of squared deviations
    double min = 0;
    double max = 0;
    std::string min_text;
    std::string max_text;
  };
  std::map<double, Stats> by_x_;
};
