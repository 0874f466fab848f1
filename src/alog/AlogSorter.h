// alogsort's logic, as the original alogsort (24.8) sorts: each entry is inserted into a
// time-ordered cache of `cache_size` entries (after those of equal time); once the cache holds
// more, its earliest entry is written. An entry that arrives later than the cache can wait
// for (a value the MOOSDB re-sends with its old stamp) is written as soon as it is earliest in
// the cache, so the output is time ordered except for those. A line identical to one already
// written in the same run of equal times is a duplicate and is left out. One pass, memory in
// the cache size.
#pragma once

#include <cstdint>
#include <deque>
#include <iosfwd>
#include <string>
#include <string_view>
#include <unordered_set>

#include "AlogEntry.h"

class AlogReader;
class OutputBuffer;

struct SortOptions {
  size_t cache_size = 1000;
};

struct SortTally {
  uint64_t entries = 0;
  uint64_t resorts = 0;             // entries that went in before the cache's latest one
  uint64_t duplicates = 0;          // identical lines left out
  uint64_t out_of_order_pairs = 0;  // adjacent entries with decreasing time (--check)
};

class AlogSorter {
 public:
  explicit AlogSorter(SortOptions options) : options_(options) {}

  // Copies the header, then the entries as sorted above.
  void sort(AlogReader& reader, OutputBuffer& out);
  // Lists each adjacent out-of-order pair on `os`, as the original's --check does.
  void check(AlogReader& reader, std::ostream& os);
  const SortTally& tally() const { return tally_; }

 private:
  struct Cached {
    double time;
    std::string line;
  };
  void write(const Cached& entry, OutputBuffer& out);

  SortOptions options_;
  SortTally tally_;
  std::deque<Cached> cache_;
  // The lines written in the current run of equal times, for the duplicate test.
  std::unordered_set<std::string> run_;
  double run_time_ = 0;
};
