// aloggrep's logic: keep the entries whose variable or source matches, optionally sorted and
// de-duplicated, reduced to chosen columns or sub-fields, or to the first/final match. Every
// rule below is what the original aloggrep (24.8) does on the same log; docs/alog-tools.md
// lists the odd ones.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "AlogEntry.h"
#include "FilterReport.h"
#include "NamePattern.h"

class AlogReader;
class OutputBuffer;

enum class GrepColumn { Time, Var, Src, Val };
enum class GrepPick { All, First, Final };

struct GrepOptions {
  NamePatternList patterns;
  bool sort = false;                    // --sort, -s
  bool remove_duplicates = false;       // --duplicates, -d: only while sorting, as the original
  bool header = true;                   // copy the header (off with -q, -nc and the data modes)
  bool count_comments = false;          // -nc: header lines count as excluded lines and chars
  bool gap_lines = false;               // -gl: keep *_GAP and *_LEN variables (dropped otherwise)
  bool keep_bad = false;                // -kb: copy lines that are no entry
  std::vector<GrepColumn> columns;      // empty: whole lines; else --format=...
  char separator = ' ';                 // --csc ',', --cso ':', --css ';', --csw ' '
  std::vector<std::string> subpattern;  // --subpat=KEY[:KEY...]
  bool keep_keys = false;               // --kk: sub-fields printed as key=value
  GrepPick pick = GrepPick::All;        // --first, --final
};

// Parses a --format value ("time:val", "val", "time:var:val", "time:src:val"); false if a
// field is unknown. A format ending in "src" prints the source alone (the original's).
bool parseGrepColumns(const std::string& spec, std::vector<GrepColumn>& columns);

class AlogGrepper {
 public:
  explicit AlogGrepper(GrepOptions options) : options_(std::move(options)) {}

  // Streams `reader` into `out`. Sorting streams too, in two passes over the file:
  // `second_pass` is another reader of it (without one, file order is kept). Sorted, the
  // data modes keep every entry (the one-per-time rule is the original's unsorted output).
  void run(AlogReader& reader, OutputBuffer& out, AlogReader* second_pass = nullptr);
  const FilterTally& tally() const { return tally_; }

 private:
  bool matches(const AlogEntry& entry) const;
  // The text written for one kept entry in the data modes (--format, --subpat).
  void renderColumns(const AlogEntry& entry, std::string& text) const;
  void runSorted(AlogReader& first, AlogReader& second, OutputBuffer& out);

  GrepOptions options_;
  FilterTally tally_;
};
