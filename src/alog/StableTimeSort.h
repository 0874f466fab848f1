// A full, stable time sort of an .alog file's (selected) entries that streams: pLogger's
// lines are mostly only locally out of order (batch boundaries), so a bounded cache sorts them
// in one pass: an entry waits in a min-heap of `cache_size` entries and leaves it in time
// order. The few entries that come later than the cache can wait for (values the DB re-sends
// with old stamps) are found by a first pass over the file, held in memory and merged in, so
// the output is fully sorted (equal times in file order) while memory stays in the cache size
// plus those few entries. aloggrep -s sorts this way, as the original's aloggrep does.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "AlogEntry.h"

class AlogReader;

struct StableTimeSortHooks {
  // Whether an entry takes part and as what text. Called once per entry in each of the two
  // passes, in file order, so it may keep state as long as `restart` resets it in between.
  std::function<bool(const AlogEntry& entry, std::string& text)> select;
  std::function<void()> restart;
  // The header lines (the comment lines before the first entry), in the second pass.
  std::function<void(std::string_view line)> header;
  // Each selected entry's text, in time order, in the second pass.
  std::function<void(double time, std::string_view text)> emit;
};

// `first` and `second` are two readers of the same file, read one after the other.
void stableTimeSort(AlogReader& first, AlogReader& second, const StableTimeSortHooks& hooks,
                    size_t cache_size = 1000);
