// The synchronous log (.slog, essentials.md §4.7): one row per sync period with the latest
// double each synchronous variable received in that period, NaN where none came (strings
// count as none). The column labels and a line of times are repeated every 30 rows so a
// long table stays readable.
#pragma once

#include <cmath>
#include <string>
#include <unordered_map>
#include <vector>

#include "MOOSMsg.h"

class SyncLogTable {
 public:
  explicit SyncLogTable(std::vector<std::string> vars);
  const std::vector<std::string>& vars() const { return vars_; }

  // The column list, the closing line, then the labels; `banner` is the %% header block.
  void appendHeader(std::string& out, const std::string& banner, double since_start) const;
  // Takes a message for one of the columns (others are ignored).
  void note(const CMOOSMsg& msg);
  // Appends one row at `since_start` seconds and makes every column stale.
  void appendRow(std::string& out, double since_start);

 private:
  void appendLabels(std::string& out, double since_start) const;
  std::vector<std::string> vars_;
  std::unordered_map<std::string, size_t> column_of_;
  std::vector<double> values_;  // NaN = stale
  size_t rows_ = 0;
};
