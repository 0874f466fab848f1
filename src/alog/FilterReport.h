// The tally and closing report shared by the tools that keep some entries and drop the
// rest (aloggrep, alogrm).
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <set>
#include <string>

#include "AlogEntry.h"

struct FilterTally {
  void keep(const AlogEntry& entry);
  void drop(const AlogEntry& entry);

  uint64_t lines_kept = 0;
  uint64_t lines_dropped = 0;
  uint64_t chars_kept = 0;
  uint64_t chars_dropped = 0;
  uint64_t resorts = 0;
  std::set<std::string, std::less<>> kept_vars;
};

// The closing report aloggrep and alogrm print (resorts only when sorting).
void printFilterReport(std::ostream& os, const FilterTally& tally, bool show_resorts);
