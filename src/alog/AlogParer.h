// alogpare's logic, in two passes over the file: the first notes the times of the "mark"
// variables' entries; the second drops "pare" variables' entries farther than half the
// window from every mark, and "hit" variables' entries everywhere.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

class AlogReader;
class OutputBuffer;

// A comma-separated list of names with '*' and '?' wildcards ("BHV_IPF,VIEW_*,*ITER_GAP").
class WildcardList {
 public:
  void addList(const std::string& comma_list);
  bool matches(std::string_view name) const;
  bool empty() const { return patterns_.empty(); }

 private:
  std::vector<std::string> patterns_;
};

struct PareOptions {
  WildcardList mark_vars;
  WildcardList pare_vars;
  WildcardList hit_vars;
  double window = 30;  // seconds, split evenly before and after each mark
};

struct PareTally {
  uint64_t marks = 0;
  uint64_t lines = 0;
  uint64_t pared = 0;
  uint64_t hit = 0;
};

class AlogParer {
 public:
  explicit AlogParer(PareOptions options) : options_(std::move(options)) {}
  // With `progress`, each pass shows the original's '+' per 10,000 lines and its line count.
  void findMarks(AlogReader& first_pass, std::ostream* progress = nullptr);
  void pare(AlogReader& second_pass, OutputBuffer& out, std::ostream* progress = nullptr);
  const PareTally& tally() const { return tally_; }
  const std::vector<double>& marks() const { return marks_; }  // sorted

 private:
  bool nearMark(double t) const;

  PareOptions options_;
  std::vector<double> marks_;  // sorted
  PareTally tally_;
};
