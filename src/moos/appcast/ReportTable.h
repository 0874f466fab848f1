// A plain-text table for appcast reports: header lines, a line of dashes under each column's
// header, then the rows, every column as wide as its widest cell and two blanks between
// columns (the layout of the guide's appcast listings, e.g. pEchoVar's "Source Dest Hits").
#pragma once

#include <string>
#include <vector>

class ReportTable {
 public:
  // One or more header lines (a two-line header gives "Time" over "Recd").
  explicit ReportTable(std::vector<std::vector<std::string>> headers);
  void addRow(std::vector<std::string> cells);
  size_t rowCount() const { return rows_.size(); }
  // Every line ends with '\n'; trailing blanks are trimmed.
  std::string text() const;

 private:
  std::vector<std::vector<std::string>> headers_;
  std::vector<std::vector<std::string>> rows_;
};
