// alogrm's logic, the complement of aloggrep: drop the entries whose variable or source
// matches, and optionally every string-valued, number-valued or malformed line.
#pragma once

#include "FilterReport.h"
#include "NamePattern.h"

class AlogReader;
class OutputBuffer;

struct RemoveOptions {
  NamePatternList patterns;
  bool strings = false;  // --nostr
  bool numbers = false;  // --nonum
  bool clean = false;    // --clean: also lines with a non-numeric time or no value
};

class AlogRemover {
 public:
  explicit AlogRemover(RemoveOptions options) : options_(std::move(options)) {}
  void run(AlogReader& reader, OutputBuffer& out);
  const FilterTally& tally() const { return tally_; }
  // Lines --clean removed because they were not entries at all.
  uint64_t cleanedLines() const { return cleaned_; }

 private:
  bool removes(const AlogEntry& entry) const;

  RemoveOptions options_;
  FilterTally tally_;
  uint64_t cleaned_ = 0;
};
