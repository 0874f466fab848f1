// aloggrep's logic: keep the entries whose variable or source matches, optionally sorted,
// de-duplicated, reduced to chosen columns, to one sub-field, or to the first/final match.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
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
  bool sort = false;                // --sort, -s
  bool remove_duplicates = false;   // --duplicates, -d
  bool report = true;               // off with --no_report, -q
  std::vector<GrepColumn> columns;  // empty: whole lines; else --format=...
  char separator = ' ';             // --cso ':' , --csc ','
  std::string subpattern;           // --subpat=FIELD
  GrepPick pick = GrepPick::All;    // --first, --final
};

// Parses a --format value ("time:val", "val", "time:var:src:val"); false if unknown.
bool parseGrepColumns(const std::string& spec, std::vector<GrepColumn>& columns);

class AlogGrepper {
 public:
  explicit AlogGrepper(GrepOptions options) : options_(std::move(options)) {}

  // Streams `reader` into `out`. Header lines are copied unless columns are chosen or a
  // single (first/final) line is asked for. Sorting streams too, in two passes over the
  // file: `second_pass` is another reader of it (without one, file order is kept).
  void run(AlogReader& reader, OutputBuffer& out, AlogReader* second_pass = nullptr);
  const FilterTally& tally() const { return tally_; }

 private:
  // The text written for one kept entry; false if --subpat finds no such field.
  bool render(const AlogEntry& entry, std::string& text) const;
  // Match, render, de-duplicate and count one entry; true if it is kept.
  bool select(const AlogEntry& entry, std::string& text);
  void restart();

  GrepOptions options_;
  FilterTally tally_;
  // The duplicates pLogger writes are the MOOSDB re-sending a variable's latest value, so
  // comparing with each variable's last kept line finds them in memory per variable.
  std::unordered_map<std::string, std::string> last_by_var_;
  std::string var_key_;
  double latest_ = 0;
  bool any_kept_ = false;
};
