// alogrm's logic, the complement of aloggrep: drop the entries whose variable or source
// matches, and optionally every string-valued or number-valued entry, or (--clean) every line
// that is no usable entry. Header lines are copied and, as in the original's report, counted
// as retained lines.
#pragma once

#include "AlogEntry.h"
#include "FilterReport.h"
#include "NamePattern.h"

class AlogReader;
class OutputBuffer;

struct RemoveOptions {
  NamePatternList patterns;
  bool strings = false;  // --nostr
  bool numbers = false;  // --nonum
  bool clean = false;    // --clean: lines with a non-numeric (or negative) time or no value column
};

class AlogRemover {
 public:
  explicit AlogRemover(RemoveOptions options) : options_(std::move(options)) {}
  void run(AlogReader& reader, OutputBuffer& out);
  const FilterTally& tally() const { return tally_; }

 private:
  bool removes(const AlogEntry& entry) const;

  RemoveOptions options_;
  FilterTally tally_;
};
