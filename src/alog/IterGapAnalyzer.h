// alogiter's logic: every appcasting app posts <APP>_ITER_GAP (observed over requested
// iterate period) and <APP>_ITER_LEN (seconds spent in Iterate). Per app, their maximum,
// mean and the fraction of samples over a few thresholds say whether it kept up.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

struct AlogEntry;
struct IterTableLayout;  // the original's table heads and column places

class IterGapAnalyzer {
 public:
  void add(const AlogEntry& entry);
  void print(std::ostream& os) const;

 private:
  struct Series {
    double max = 0;
    double sum = 0;
    uint64_t count = 0;
    std::vector<uint64_t> over;  // per threshold
  };
  static void addSample(Series& s, double value, const std::vector<double>& thresholds);
  static void printTable(std::ostream& os, const IterTableLayout& layout,
                         const std::map<std::string, Series>& table);

  std::map<std::string, Series> gaps_;
  std::map<std::string, Series> lens_;
};
