// alogsort's logic. pLogger's lines are mostly only locally out of order (batch
// boundaries), so a bounded cache sorts them in one streaming pass: an entry waits in a
// min-heap of `cache_size` entries and leaves it in time order. The few entries that come
// later than the cache can wait for (values the DB re-sends with old stamps) are found by
// a first pass over the times alone, held in memory and merged in, so the output is always
// fully sorted while memory stays in the cache size plus those few entries.
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>

#include "AlogEntry.h"

class AlogReader;
class OutputBuffer;

struct SortOptions {
  size_t cache_size = 1000;
};

struct SortTally {
  uint64_t entries = 0;
  uint64_t out_of_order_pairs = 0;  // adjacent entries with decreasing time (--check)
  uint64_t held_aside = 0;          // arrived later than the cache could wait for
};

// Decides whether an entry goes to the output and as what text. It is called once per
// entry in each of the two passes, in file order, so it may keep state as long as
// `restart` resets that state between the passes.
using SortRenderer = std::function<bool(const AlogEntry& entry, std::string& text)>;

struct SortHooks {
  SortRenderer render;
  std::function<void()> restart;
  bool copy_header = true;
};

class AlogSorter {
 public:
  explicit AlogSorter(SortOptions options) : options_(options) {}

  // Copies the header and the entries in time order (equal times keep file order).
  // `first` and `second` are two readers of the same file, read one after the other.
  void sort(AlogReader& first, AlogReader& second, OutputBuffer& out);
  // The same for a selection of the entries, rendered by `hooks` (aloggrep -s).
  void sort(AlogReader& first, AlogReader& second, OutputBuffer& out, const SortHooks& hooks);
  // Lists each adjacent out-of-order pair on `os`, as the original's --check does.
  void check(AlogReader& reader, std::ostream& os);
  const SortTally& tally() const { return tally_; }

 private:
  SortOptions options_;
  SortTally tally_;
};
