// The tally and closing report shared by the tools that keep some lines and drop the rest
// (aloggrep, alogrm).
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <set>
#include <string>
#include <string_view>

struct FilterTally {
  // A kept entry of variable `var`, `chars` long (without its newline).
  void keep(std::string_view var, size_t chars);
  // A kept line that is no entry (alogrm counts the header it copies).
  void keepLine(size_t chars);
  void drop(size_t chars);

  uint64_t lines_kept = 0;
  uint64_t lines_dropped = 0;
  uint64_t chars_kept = 0;
  uint64_t chars_dropped = 0;
  uint64_t resorts = 0;
  std::set<std::string, std::less<>> kept_vars;
};

// How the report names the dropped lines: aloggrep's "excluded", alogrm's "deleted".
enum class DroppedWord { Excluded, Deleted };

// The closing report, as the original tools print it (resorts only when sorting).
void printFilterReport(std::ostream& os, const FilterTally& tally, bool show_resorts,
                       DroppedWord dropped = DroppedWord::Excluded);
